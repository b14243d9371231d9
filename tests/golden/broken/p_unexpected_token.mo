// vmtc: flatten -m UnexpectedToken
// A stray ')' in an expression.
model UnexpectedToken
  Real x;
equation
  x = (1 + 2));
end UnexpectedToken;

// Result:
// broken/p_unexpected_token.mo:6:14: error[P001]: syntax error: unexpected ')', expected ';', '[', ':', string, 'and', ...
//  6 |   x = (1 + 2));
//    |              ^
// 1 error found
// exit: 1
// endResult
