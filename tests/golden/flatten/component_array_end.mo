// vmtc: flatten -m E
// end in a subscript of a component array is the size of that dimension (MLS 10.5.1):
// c[end].x is c[3].x and c[end - 1].x is c[2].x.
model C
  Real x;
end C;
model E
  C c[3];
  Real v[3];
equation
  for i in 1:3 loop
    c[i].x = i;
  end for;
  v = {c[end].x, c[end-1].x, c[1].x};
end E;

// Result:
// class E
//   Real c[1].x;
//   Real c[2].x;
//   Real c[3].x;
//   Real v[3];
// equation
//   c[1].x = 1;
//   c[2].x = 2;
//   c[3].x = 3;
//   v = {c[3].x, c[2].x, c[1].x};
// end E;
// exit: 0
// endResult
