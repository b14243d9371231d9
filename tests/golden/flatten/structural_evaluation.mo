// vmtc: flatten -m Ev
// Structural evaluation of the built-ins (MLS 3.7): mod(-7, 3) = 2 (floor), rem(-7, 3) = -1 and
// div(-7, 3) = -2 (truncation), integer() is floor (integer(-0.5) = -1), floor/ceil, ^ of
// Integers as Real in a comparison, size of zeros(2, 3), sum/product/min of vectors, abs, sqrt.
model Ev
  Real a[mod(-7, 3)];
  Real b[rem(-7, 3) + 2];
  Real c[div(-7, 3) + 4];
  Real d[integer(2.7)];
  Real e[integer(-0.5) + 2];
  Real f[if 2 ^ 3 > 7.5 then 2 else 1];
  Real g[max(integer(floor(-1.5)), 0) + integer(ceil(1.2))];
  Real h[size(zeros(2, 3), 2)];
  Real i[sum({1, 2}) * product({1, 2})];
  Real j[integer(abs(-3.9))];
  Real k[min({4, 2, 3})];
  Real l[integer(sqrt(16))];
end Ev;

// Result:
// class Ev
//   Real a[2];
//   Real b[1];
//   Real c[2];
//   Real d[2];
//   Real e[1];
//   Real f[2];
//   Real g[2];
//   Real h[3];
//   Real i[6];
//   Real j[3];
//   Real k[2];
//   Real l[4];
// end Ev;
// exit: 0
// endResult
