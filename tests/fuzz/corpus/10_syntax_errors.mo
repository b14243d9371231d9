model Errors
  Real x = ;
  Real y
equation
  x := 1;
  y = (a, b);
  z = a - -b;
  if x then y = 1 end if;
end Wrong;
