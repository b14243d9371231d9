// vmtc: flatten -m ShortArrayType
// A short class with dimensions (type Vec = Real[3](each unit = "m")): the type dimensions come
// after the declaration dimensions, so Vec w[2] is Real w[2, 3] (MLS 10.1).
type Vec = Real[3](each unit = "m");
model ShortArrayType
  Vec v = {1, 2, time};
  Vec w[2];
equation
  w = {v, v};
end ShortArrayType;

// Result:
// class ShortArrayType
//   Real v[3](each unit = "m") = {1, 2, time};
//   Real w[2, 3](each unit = "m");
// equation
//   w = {v, v};
// end ShortArrayType;
// exit: 0
// endResult
