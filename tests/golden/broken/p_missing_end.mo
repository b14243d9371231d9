// vmtc: flatten -m MissingEnd broken/input/missing_end.mo
// A class whose 'end' is missing at the end of the file. The broken text is in broken/input/ so
// that the end of file is not after this file's Result block.

// Result:
// broken/input/missing_end.mo:5:1: error[P001]: syntax error: unexpected end of file, expected '(', '[', '{', '.', identifier, ...
// 1 error found
// exit: 1
// endResult
