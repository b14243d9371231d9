// vmtc: check -m TopLevelInputs
// Hand count: u[2] are top-level inputs (known from outside, not unknowns); unknowns s, y = 2;
// equations 2. Balanced.
// Structural analysis: s = u[1] + u[2] depends only on inputs, so it is removed like a constant
// alias; y = 2 * s is the one explicit block left.
block TopLevelInputs
  input Real u[2];
  output Real y;
  Real s;
equation
  s = u[1] + u[2];
  y = 2 * s;
end TopLevelInputs;

// Result:
// model TopLevelInputs
//   variables:        4 scalars (2 unknowns, 2 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         yes
//   aliases removed:  1
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           1 (1 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
