// vmtc: flatten -m MissingSemicolon
// A declaration without ';': the error is reported at the next token, with a help naming the line.
model MissingSemicolon
  Real x
  Real y;
equation
  x = y;
  y = 1;
end MissingSemicolon;

// Result:
// broken/p_missing_semicolon.mo:5:3: error[P001]: syntax error: unexpected identifier 'Real', expected ';', '=', ':=', ',', '(', ...
//  5 |   Real y;
//    |   ^~~~
// help: add ';' at the end of line 4
// 1 error found
// exit: 1
// endResult
