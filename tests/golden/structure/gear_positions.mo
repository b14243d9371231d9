// vmtc: check -m RigidGear
// Two inertias coupled by an ideal gear on the angles, phi1 = ratio * phi2. Reference: the
// constraint removes one of the two rotational degrees of freedom, so 2 states (one angle and one
// speed); Pantelides differentiates the angle constraint twice (to reach the accelerations that
// contain the gear torque) and the two kinematic equations once: 4 differentiated equations,
// index 3 for this position-level formulation (the MSL IdealGear form).
model RigidGear
  parameter Real J1 = 1, J2 = 2, ratio = 3;
  Real phi1, w1, phi2, w2, tau;
equation
  der(phi1) = w1;
  der(phi2) = w2;
  J1 * der(w1) = 1 - tau;
  J2 * der(w2) = ratio * tau;
  phi1 = ratio * phi2;
end RigidGear;

// Result:
// model RigidGear
//   variables:        8 scalars (5 unknowns, 0 top-level inputs, 3 parameters, 0 constants)
//   state candidates: 4
//   equations:        5 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            3 (4 equations differentiated)
//   states:           2: phi2, w2
//   dummy derivatives: 4: der(phi1), der(w1), der(der(phi1)), der(der(phi2))
//   blocks:           5 (4 explicit assignments)
//   implicit system:  5 equations, 1 algebraic loops (largest 5), torn to 1 iteration variables
//   initialization:   2 conditions (0 given, 2 states at their start values), start values of the states
// exit: 0
// endResult
