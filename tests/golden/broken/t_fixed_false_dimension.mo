// vmtc: flatten -m FD
// A fixed = false parameter cannot size an array: its value is only known after initialization
// (MLS 8.6).
model FD
  parameter Integer n(fixed = false, start = 2);
  Real x[n];
initial equation
  n = 3;
end FD;

// Result:
// broken/t_fixed_false_dimension.mo:5:21: error[T007]: parameter 'n' has fixed = false: its value is computed at initialization
//  5 |   parameter Integer n(fixed = false, start = 2);
//    |                     ^
// help: structural values (array sizes, for ranges, conditions) must be known before simulation
// 1 error found
// exit: 1
// endResult
