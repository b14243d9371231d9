// vmtc: flatten -m UnterminatedString broken/input/unterminated_string.mo
// A string literal that is never closed. The broken text is in broken/input/ because here the
// string would run on into this file's Result block.

// Result:
// broken/input/unterminated_string.mo:2:24: error[P003]: unterminated string
//  2 |   parameter String s = "no end;
//    |                        ^
// help: close the string with '"'
// 1 error found
// exit: 1
// endResult
