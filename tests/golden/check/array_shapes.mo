// vmtc: check -m Sh2
// Array equation sizes from shape inference (MLS 10.6): matrix*vector [2], vector*vector scalar,
// matrix*matrix [2,2], element-wise [2,3], index vector [3], column slices [2], cross +
// reduction constructor [3], outerProduct + fill - matrix [2,3]. Hand count: unknowns v 3, w 2,
// s 1, C 4, D 6, e 3, f 2, g 3, h 6 = 30; parameters A, B 12. Equations: the binding of v 3 and
// the equations 2 + 1 + 4 + 6 + 3 + 2 + 3 + 6 = 27: 30. Balanced.
model Sh2
  parameter Real A[2, 3] = [1, 2, 3; 4, 5, 6];
  parameter Real B[3, 2] = transpose(A);
  Real v[3] = {1, 2, time};
  Real w[2];
  Real s;
  Real C[2, 2];
  Real D[2, 3];
  Real e[3];
  Real f[2];
  Real g[3];
  Real h[2, 3];
equation
  w = A * v;
  s = v * v;
  C = A * B;
  D = 2 * A + A / 2 - A .* A;
  e = v[{1, 3, 2}];
  f = A[:, 1] + A[:, end];
  g = cross(v, v) + {sum(A[:, j]) for j in 1:3};
  h = outerProduct({1, 2}, v) + fill(1, 2, 3) - A;
end Sh2;

// Result:
// model Sh2
//   variables:        42 scalars (30 unknowns, 0 top-level inputs, 12 parameters, 0 constants)
//   state candidates: 0
//   equations:        30 (0 initial)
//   balanced:         yes
// exit: 0
// endResult
