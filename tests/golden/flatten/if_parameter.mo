// vmtc: flatten -m IfParameter
// An if-equation with parameter conditions selects its branch during flattening (the first true
// branch; here the elseif).
model IfParameter
  parameter Integer mode = 2;
  Real x;
  Real y;
equation
  if mode == 1 then
    x = 1;
  elseif mode == 2 then
    x = 2;
  else
    x = 3;
  end if;
  if mode > 5 then
    y = 0;
  else
    y = time;
  end if;
end IfParameter;

// Result:
// class IfParameter
//   parameter Integer mode = 2;
//   Real x;
//   Real y;
// equation
//   x = 2;
//   y = time;
// end IfParameter;
// exit: 0
// endResult
