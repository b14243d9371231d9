// vmtc: check -m FixedNeg
// x = -y with fixed starts 1 and -1: the negated alias is consistent, so no A001; y is removed as
// an alias of -x, x is the state. A pure ODE after alias elimination: index 0.
model FixedNeg
  Real x(start = 1, fixed = true);
  Real y(start = -1, fixed = true);
equation
  der(x) = 1;
  x = -y;
end FixedNeg;

// Result:
// model FixedNeg
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        2 (0 initial)
//   balanced:         yes
//   aliases removed:  1
//   index:            0 (0 equations differentiated)
//   states:           1: x
//   dummy derivatives: 0: none
//   blocks:           1 (1 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   1 conditions (1 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
