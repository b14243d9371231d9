// vmtc: flatten -m UnterminatedComment broken/input/unterminated_comment.mo
// A block comment that is never closed. The broken text is in broken/input/ because here it would
// swallow this file's Result block (whose help line contains '*/').

// Result:
// broken/input/unterminated_comment.mo:2:11: error[P003]: unterminated comment
//  2 |   Real x; /* this comment
//    |           ^
// help: close the comment with '*/'
// 1 error found
// exit: 1
// endResult
