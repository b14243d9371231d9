// vmtc: check -m FixedConflict
// a = b makes one variable of two, but both have a different fixed start value: an error naming
// both declarations.
model FixedConflict
  Real a(start = 1, fixed = true), b(start = 2, fixed = true);
equation
  der(a) = -a;
  a = b;
end FixedConflict;

// Result:
// model FixedConflict
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        2 (0 initial)
//   balanced:         yes
// structure/alias_fixed_conflict.mo:5:36: error[A001]: 'b' and 'a' are the same variable (connected or equated) but have different fixed start values (2.0 and 1.0)
//  5 |   Real a(start = 1, fixed = true), b(start = 2, fixed = true);
//    |                                    ^
// help: 'a' is declared at 5:8; keep fixed = true on one of them only
// 1 error found
// exit: 1
// endResult
