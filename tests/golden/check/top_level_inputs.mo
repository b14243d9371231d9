// vmtc: check -m TopLevelInputs
// Hand count: u[2] are top-level inputs (known from outside, not unknowns); unknowns s, y = 2;
// equations 2. Balanced.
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
// exit: 0
// endResult
