// vmtc: check -m FixedConflict
// Two variables made equal by an equation, both with fixed = true and different start values: the
// initial conditions contradict each other (alias elimination, A001).
model FixedConflict
  Real x(start = 1, fixed = true);
  Real y(start = 2, fixed = true);
equation
  der(x) = 1;
  x = y;
end FixedConflict;

// Result:
// model FixedConflict
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        2 (0 initial)
//   balanced:         yes
// broken/a_fixed_start_conflict.mo:6:8: error[A001]: 'y' and 'x' are the same variable (connected or equated) but have different fixed start values (2.0 and 1.0)
//  6 |   Real y(start = 2, fixed = true);
//    |        ^
// help: 'x' is declared at 5:8; keep fixed = true on one of them only
// 1 error found
// exit: 1
// endResult
