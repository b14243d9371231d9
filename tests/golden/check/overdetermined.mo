// vmtc: check -m Overdetermined
// Hand count: 1 unknown (x), 2 equations: over-determined, D010 with exit 1.
model Overdetermined
  Real x;
equation
  x = 1;
  x = time;
end Overdetermined;

// Result:
// model Overdetermined
//   variables:        1 scalars (1 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         no
// check/overdetermined.mo:4:8: error[D010]: model 'Overdetermined' is not balanced: 2 equations for 1 unknowns
//  4 |   Real x;
//    |        ^
// help: remove equations or add variables (MLS 4.7)
// 1 error found
// exit: 1
// endResult
