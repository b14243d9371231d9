// vmtc: flatten -m Sh
// A short model class with a modification (model B = A(k = 2)), extended with a further
// modification; a record extending a record, whose constructor takes the inherited field first
// (MLS 12.6); an array start attribute next to an each attribute.
model A
  parameter Real k = 1;
  Real x = k;
end A;
model B = A(k = 2);
model C
  extends B(k = 3);
end C;
record R0
  parameter Real a = 1;
end R0;
record R1
  extends R0;
  parameter Real b = 2;
end R1;
model Sh
  B b;
  C c;
  parameter R1 r = R1(10, 20);
  Real v[2](start = {1, 2}, each fixed = true);
equation
  der(v) = -v;
end Sh;

// Result:
// class Sh
//   parameter Real b.k = 2;
//   Real b.x = b.k;
//   parameter Real c.k = 3;
//   Real c.x = c.k;
//   parameter Real r.a = 10;
//   parameter Real r.b = 20;
//   Real v[2](start = {1, 2}, each fixed = true);
// equation
//   der(v) = -v;
// end Sh;
// exit: 0
// endResult
