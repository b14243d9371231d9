// vmtc: flatten -m MissingEnd
// A class whose 'end' is missing at the end of the file.
model MissingEnd
  Real x;
equation
  x = 1;

// Result:
// broken/p_missing_end.mo:7:1: error[P001]: syntax error: unexpected end of file, expected '(', '[', '{', '.', identifier, ...
// 1 error found
// exit: 1
// endResult
