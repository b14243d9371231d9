// vmtc: check -m AlgorithmBindings
// Hand count: unknowns a, b, c, k = 4; the algorithm assigns a, b, k (3 equations, MLS 11.1.2),
// the binding of c is 1 more; the constant m and the parameters p[3] are not unknowns, the binding
// of w[2] counts 2. With w: unknowns 6, equations 6. Balanced.
// vmtc check counts first and then rejects the algorithm section in the structural analysis
// (U001, a documented subset limit of that phase), so the run ends with exit 1.
model AlgorithmBindings
  constant Integer m = 2;
  parameter Real p[3] = {1, 2, 3};
  Real a;
  Real b;
  Real c = a + b;
  Integer k;
  Real w[m] = {p[1], p[2]} * time;
algorithm
  a := sin(time);
  b := a * 2;
  k := integer(b);
end AlgorithmBindings;

// Result:
// model AlgorithmBindings
//   variables:        10 scalars (6 unknowns, 0 top-level inputs, 3 parameters, 1 constants)
//   state candidates: 0
//   equations:        6 (0 initial)
//   balanced:         yes
// vmtc: error[U001]: not supported: algorithm sections in models (structural analysis handles equations only)
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
