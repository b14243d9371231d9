// vmtc: flatten -m DivisionByZero
// A structural expression that divides by zero.
model DivisionByZero
  Real z[div(3, 0)];
end DivisionByZero;

// Result:
// broken/t_division_by_zero.mo:4:10: error[T010]: division by zero in div
//  4 |   Real z[div(3, 0)];
//    |          ^~~~~~~~~
// help: this value is needed before simulation
// 1 error found
// exit: 1
// endResult
