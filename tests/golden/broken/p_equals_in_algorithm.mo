// vmtc: flatten -m EqualsInAlgorithm
// '=' in an algorithm section.
model EqualsInAlgorithm
  Real x;
algorithm
  x = 1;
end EqualsInAlgorithm;

// Result:
// broken/p_equals_in_algorithm.mo:6:5: error[P001]: syntax error: unexpected '=', expected ':=', '(', '[' or '.'
//  6 |   x = 1;
//    |     ^
// help: use ':=' in algorithm sections
// 1 error found
// exit: 1
// endResult
