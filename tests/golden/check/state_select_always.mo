// vmtc: check -m Pendulum
// stateSelect = StateSelect.always on x and vx makes them the states of the index-3 pendulum
// (instead of y, vy in pendulum_index3.mo); der(y), der(vy) and the second derivatives become the
// dummy derivatives.
model Pendulum
  parameter Real L = 1;
  parameter Real m = 1;
  parameter Real g = 9.81;
  Real x(start = 1, stateSelect = StateSelect.always);
  Real y;
  Real vx(stateSelect = StateSelect.always);
  Real vy;
  Real F;
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -F * x / L;
  m * der(vy) = -F * y / L - m * g;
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
//   states:           2: x, vx
//   dummy derivatives: 4: der(y), der(vy), der(der(x)), der(der(y))
//   blocks:           5 (3 explicit assignments)
//   implicit system:  6 equations, 1 algebraic loops (largest 5), torn to 2 iteration variables
//   initialization:   2 conditions (0 given, 2 states at their start values), start values of the states
// exit: 0
// endResult
