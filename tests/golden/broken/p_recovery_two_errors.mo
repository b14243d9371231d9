// vmtc: flatten -m SE
// Error recovery at ";": two syntax errors in one file are both reported.
model SE
  Real x = ;
  Real y;
equation
  y = 2 * ;
  x = y;
end SE;

// Result:
// broken/p_recovery_two_errors.mo:4:12: error[P001]: syntax error: unexpected ';', expected '(', '[', '{', '.', identifier, ...
//  4 |   Real x = ;
//    |            ^
// broken/p_recovery_two_errors.mo:7:11: error[P001]: syntax error: unexpected ';', expected '(', '[', '{', '.', identifier, ...
//  7 |   y = 2 * ;
//    |           ^
// 2 errors found
// exit: 1
// endResult
