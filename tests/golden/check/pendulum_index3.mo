// vmtc: check -m Pendulum
// The index-3 pendulum. Hand count: unknowns x, y, vx, vy, F = 5, equations 5, balanced; state
// candidates x, y, vx, vy. Index reduction (Pantelides): the constraint is differentiated twice
// and der(x) = vx, der(y) = vy once each: 4 equations differentiated, index 3, 2 states. With
// y, vy as states, der(x), der(vx) and the second derivatives der(der(x)), der(der(y)) are dummy
// derivatives: 9 equations for x, vx, F, der(y), der(vy) and the 4 dummies. Blocks: der(x) (from
// the first derivative of the constraint), vx and der(y) are explicit; the constraint is one
// implicit equation for x; F, der(vx), der(vy) and the second derivatives form one loop of 5.
// 3 explicit + 1 + 5 = 9.
model Pendulum
  parameter Real L = 1;
  parameter Real m = 1;
  parameter Real g = 9.81;
  Real x(start = 1);
  Real y;
  Real vx;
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
//   states:           2: $stateSet1.x[1], $stateSet2.x[1]
//   dummy derivatives: 6: der(x), der(y), der(vx), der(vy), der(der(x)), der(der(y))
//   dynamic state sets: 2: 1 of {vx, vy, der(x), der(y)}; 1 of {x, y} (chosen at run time)
//   blocks:           5 (0 explicit assignments)
//   implicit system:  13 equations, 3 algebraic loops (largest 5), torn to 11 iteration variables
//   initialization:   2 conditions (0 given, 2 states at their start values), start values of the states
// exit: 0
// endResult
