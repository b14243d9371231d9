// vmtc: flatten -m EachModification
// 'each' on an attribute of an array variable and on a parameter of a component array.
model P
  parameter Real r[2] = {1, 2};
  Real q;
equation
  q = r[1] + r[2];
end P;

model EachModification
  Real x[3](each start = 1, each fixed = true);
  P p[2](each r = {5, 6});
equation
  der(x) = -x;
end EachModification;

// Result:
// class EachModification
//   Real x[3](each start = 1, each fixed = true);
//   parameter Real p[1].r[2] = {5, 6};
//   Real p[1].q;
//   parameter Real p[2].r[2] = {5, 6};
//   Real p[2].q;
// equation
//   der(x) = -x;
//   p[1].q = p[1].r[1] + p[1].r[2];
//   p[2].q = p[2].r[1] + p[2].r[2];
// end EachModification;
// exit: 0
// endResult
