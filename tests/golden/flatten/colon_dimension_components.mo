// vmtc: flatten -m Colons
// ':' dimensions sized by the binding in the model, in a component's class and in a record
// (MLS 10.1): a[3], s.b[4], r.c[2].
record R
  parameter Real c[:] = {1, 2};
end R;
model Sub
  parameter Real b[:] = {4, 5, 6, 7};
end Sub;
model Colons
  parameter Real a[:] = {1, 2, 3};
  Sub s;
  R r;
  Real x[size(a, 1)];
equation
  x = a;
end Colons;

// Result:
// class Colons
//   parameter Real a[3] = {1, 2, 3};
//   parameter Real s.b[4] = {4, 5, 6, 7};
//   parameter Real r.c[2] = {1, 2};
//   Real x[3];
// equation
//   x = a;
// end Colons;
// exit: 0
// endResult
