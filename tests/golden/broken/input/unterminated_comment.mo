model UnterminatedComment
  Real x; /* this comment
  goes on
end UnterminatedComment;
