// vmtc: flatten -m UnterminatedComment
// A block comment that is never closed.
model UnterminatedComment
  Real x; /* this comment
  goes on
end UnterminatedComment;

// Result:
// broken/p_unterminated_comment.mo:10:45: error[P003]: unterminated quoted identifier
//  10 | //  12 | // help: close the comment with '*/'
//     |                                             ^
// help: close the identifier with "'" on the same line
// broken/p_unterminated_comment.mo:17:1: error[P001]: syntax error: unexpected end of file, expected '[', '.' or identifier
// 2 errors found
// exit: 1
// endResult
