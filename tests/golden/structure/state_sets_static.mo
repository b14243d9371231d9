// vmtc: check -m Coupled
// Two constraints side by side: a gear (phi1 = 2 phi2, a constant Jacobian: the static choice
// stays valid, no state set) and a point on a circle (x^2 + y^2 = 1: a dynamic set of 1 state
// of {x, y}, 1 of {vx, vy, der(x), der(y)}). Expected states: phi2 and w2 (gear, static) and the
// two set states.
model Coupled
  Real phi1, phi2, w1, w2, tau;
  Real x(start = 1), y, vx, vy, F;
equation
  der(phi1) = w1;
  der(phi2) = w2;
  der(w1) = 1 - tau;
  der(w2) = 2 * tau;
  phi1 = 2 * phi2;
  der(x) = vx;
  der(y) = vy;
  der(vx) = -x * F;
  der(vy) = -y * F - 9.81;
  x ^ 2 + y ^ 2 = 1;
end Coupled;

// Result:
// model Coupled
//   variables:        10 scalars (10 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 8
//   equations:        10 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            3 (8 equations differentiated)
//   states:           4: phi2, w2, $stateSet1.x[1], $stateSet2.x[1]
//   dummy derivatives: 10: der(phi1), der(w1), der(x), der(y), der(vx), der(vy), der(der(phi1)), der(der(phi2)), der(der(x)), der(der(y))
//   dynamic state sets: 2: 1 of {vx, vy, der(x), der(y)}; 1 of {x, y} (chosen at run time)
//   blocks:           10 (4 explicit assignments)
//   implicit system:  18 equations, 4 algebraic loops (largest 5), torn to 12 iteration variables
//   initialization:   4 conditions (0 given, 4 states at their start values), start values of the states
// exit: 0
// endResult
