// vmtc: check -m Pendulum
// The planar pendulum in Cartesian coordinates. Reference (Hairer and Wanner, Solving ODE II,
// section VII.1): one mechanical degree of freedom, so 2 states; the length constraint is
// differentiated twice: index 3. The chosen states are y and vy (x, vx follow from the
// constraint; a fixed choice breaks down where y would be ill-conditioned, see the note in
// docs/architecture.md on dynamic state selection).
model Pendulum
  parameter Real L = 1, m = 1, g = 9.81;
  Real x(start = 1), y(start = 0), vx, vy, F;
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -x * F / L;
  m * der(vy) = -y * F / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
end Pendulum;

// Result:
// model Pendulum
//   variables:        8 scalars (5 unknowns, 0 top-level inputs, 3 parameters, 0 constants)
//   state candidates: 4
//   equations:        5 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            3 (4 equations differentiated)
//   states:           2: y, vy
//   dummy derivatives: 4: der(x), der(vx), der(der(x)), der(der(y))
//   blocks:           5 (3 explicit assignments)
//   implicit system:  6 equations, 1 algebraic loops (largest 5), torn to 2 iteration variables
//   initialization:   2 conditions (0 given, 2 states at their start values), start values of the states
// exit: 0
// endResult
