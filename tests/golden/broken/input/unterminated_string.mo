model UnterminatedString
  parameter String s = "no end;
  Real x;
end UnterminatedString;
