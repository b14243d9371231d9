// vmtc: flatten -m EnumDims
// An enumeration type as an array dimension and as a for range, enumeration ranges, subscripts by
// literals, and Integer()/String() of literals in structural expressions (MLS 10.1, 8.3.2.1,
// 10.5, 4.9.5.2): z[E] has 3 elements, z[E.b] is z[2], Integer(E.c) = 3, String(E.b) = "b".
type E = enumeration(a, b, c);
model EnumDims
  parameter Integer n = Integer(E.c);
  parameter Boolean named = String(E.b) == "b";
  Real z[E];
  Real w[E];
  Real y[n];
  Real q[if named then 2 else 1];
equation
  for e in E loop
    z[e] = Integer(e);
  end for;
  for e in E.b:E.c loop
    w[e] = 2 * Integer(e);
  end for;
  w[E.a] = z[E.b];
  y = fill(1, n);
  q = {1, 2};
end EnumDims;

// Result:
// class EnumDims
//   parameter Integer n = Integer(E.c);
//   parameter Boolean named = String(E.b) == "b";
//   Real z[3];
//   Real w[3];
//   Real y[3];
//   Real q[2];
// equation
//   z[1] = Integer(E.a);
//   z[2] = Integer(E.b);
//   z[3] = Integer(E.c);
//   w[2] = 2 * Integer(E.b);
//   w[3] = 2 * Integer(E.c);
//   w[1] = z[2];
//   y = fill(1, n);
//   q = {1, 2};
// end EnumDims;
// exit: 0
// endResult
