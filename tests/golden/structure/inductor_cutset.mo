// vmtc: check -m InductorCutset
// Two inductors in parallel fed by an ideal current source: a cut-set of inductors and a source,
// so i1 + i2 = I(t) ties the two inductor currents. Reference: 1 state; the cut-set constraint is
// differentiated once: index 2.
model InductorCutset
  parameter Real L1 = 0.1, L2 = 0.2, I0 = 1;
  Real i1(start = 0), i2, v;
equation
  L1 * der(i1) = v;
  L2 * der(i2) = v;
  i1 + i2 = I0 * cos(time);
end InductorCutset;

// Result:
// model InductorCutset
//   variables:        6 scalars (3 unknowns, 0 top-level inputs, 3 parameters, 0 constants)
//   state candidates: 2
//   equations:        3 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            2 (1 equations differentiated)
//   states:           1: i2
//   dummy derivatives: 1: der(i1)
//   blocks:           2 (1 explicit assignments)
//   implicit system:  3 equations, 1 algebraic loops (largest 3), torn to 1 iteration variables
//   initialization:   1 conditions (0 given, 1 states at their start values), start values of the states
// exit: 0
// endResult
