// vmtc: check -m SpeedGear
// Two inertias coupled on the speeds only, w1 = ratio * w2. Reference: one independent speed, so
// 1 state; the constraint is differentiated once to reach der(w1), der(w2): index 2.
model SpeedGear
  parameter Real J1 = 1, J2 = 2, ratio = 3;
  Real w1, w2, tau;
equation
  J1 * der(w1) = 1 - tau;
  J2 * der(w2) = ratio * tau;
  w1 = ratio * w2;
end SpeedGear;

// Result:
// model SpeedGear
//   variables:        6 scalars (3 unknowns, 0 top-level inputs, 3 parameters, 0 constants)
//   state candidates: 2
//   equations:        3 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            2 (1 equations differentiated)
//   states:           1: w2
//   dummy derivatives: 1: der(w1)
//   blocks:           2 (1 explicit assignments)
//   implicit system:  3 equations, 1 algebraic loops (largest 3), torn to 1 iteration variables
//   initialization:   1 conditions (0 given, 1 states at their start values), start values of the states
// exit: 0
// endResult
