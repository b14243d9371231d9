// vmtc: flatten -m UnterminatedString
// A string literal that is never closed.
model UnterminatedString
  parameter String s = "no end;
  Real x;
end UnterminatedString;

// Result:
// broken/p_unterminated_string.mo:10:42: error[P001]: syntax error: unexpected identifier 'no', expected ';', ',', ':', string, 'and', ...
//  10 | //  10 | //  4 |   parameter String s = "no end;
//     |                                          ^~
// broken/p_unterminated_string.mo:16:1: error[P001]: syntax error: unexpected end of file, expected '.', identifier, 'algorithm', 'annotation', 'block', ...
// 2 errors found
// exit: 1
// endResult
