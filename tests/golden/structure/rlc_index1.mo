// vmtc: check -m RLCSeries
// A series RLC circuit driven by a constant source. Reference (circuit theory): the inductor
// current and the capacitor voltage are the two independent energy stores, so 2 states, index 1
// (the resistor voltage and the other currents are algebraic), nothing to differentiate.
model RLCSeries
  parameter Real R = 10, L = 0.1, C = 1e-3, V = 10;
  Real i(start = 0, fixed = true) "loop current";
  Real vC(start = 0, fixed = true) "capacitor voltage";
  Real vR, vL;
equation
  vR = R * i;
  L * der(i) = vL;
  C * der(vC) = i;
  V = vR + vL + vC;
end RLCSeries;

// Result:
// model RLCSeries
//   variables:        8 scalars (4 unknowns, 0 top-level inputs, 4 parameters, 0 constants)
//   state candidates: 2
//   equations:        4 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           2: i, vC
//   dummy derivatives: 0: none
//   blocks:           4 (4 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   2 conditions (2 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
