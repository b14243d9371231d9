// vmtc: check -m Sh3
// Array equation sizes from shape inference (MLS 10.6): matrix*vector [2], vector*vector scalar,
// matrix*matrix [2,2], element-wise [2,3], a vector of elements [3], cross + vector [3],
// element-wise with a matrix of unknowns [2,3]. Hand count: unknowns v 3, w 2, s 1, C 4, D 6, e 3,
// g 3, h 6 = 28; parameters A, B 12. Equations: the binding of v 3 and 2 + 1 + 4 + 6 + 3 + 3 + 6 =
// 25: 28. Balanced.
// Structural analysis: aliases removed 18 = v[1], v[2] (constants), C 4 and D 6 (parameter
// expressions), e 3 (e[k] = v[..]), g 3 (cross(v, v) is 0, so g[k] = v[k]); left: v[3], w 2, s,
// h 6 = 10 unknowns, each an explicit assignment. (Slices, reductions, outerProduct and fill
// are rejected by the structural analysis today: BUGS.md B32.)
model Sh3
  parameter Real A[2, 3] = [1, 2, 3; 4, 5, 6];
  parameter Real B[3, 2] = transpose(A);
  Real v[3] = {1, 2, time};
  Real w[2];
  Real s;
  Real C[2, 2];
  Real D[2, 3];
  Real e[3];
  Real g[3];
  Real h[2, 3];
equation
  w = A * v;
  s = v * v;
  C = A * B;
  D = 2 * A + A / 2 - A .* A;
  e = {v[1], v[3], v[2]};
  g = cross(v, v) + v;
  h = A .* D - A;
end Sh3;

// Result:
// model Sh3
//   variables:        40 scalars (28 unknowns, 0 top-level inputs, 12 parameters, 0 constants)
//   state candidates: 0
//   equations:        28 (0 initial)
//   balanced:         yes
//   aliases removed:  18
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           10 (10 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
