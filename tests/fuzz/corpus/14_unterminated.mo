model Broken "unterminated
  Real x;
/* never closed
end Broken;
