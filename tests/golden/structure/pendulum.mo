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
//   states:           2: $stateSet1.x[1], $stateSet2.x[1]
//   dummy derivatives: 6: der(x), der(y), der(vx), der(vy), der(der(x)), der(der(y))
//   dynamic state sets: 2: 1 of {vx, vy, der(x), der(y)}; 1 of {x, y} (chosen at run time)
//   blocks:           5 (0 explicit assignments)
//   implicit system:  13 equations, 3 algebraic loops (largest 5), torn to 11 iteration variables
//   initialization:   2 conditions (0 given, 2 states at their start values), start values of the states
// exit: 0
// endResult
