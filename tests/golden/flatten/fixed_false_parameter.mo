// vmtc: flatten -m FF
// A parameter with fixed = false is computed at initialization (MLS 8.6), so it is not a
// structural value: the if-equation on it stays.
model FF
  parameter Real p(fixed = false, start = 1);
  Real x;
initial equation
  p = -2;
equation
  if p > 0 then
    x = 1;
  else
    x = 2;
  end if;
end FF;

// Result:
// class FF
//   parameter Real p(start = 1, fixed = false);
//   Real x;
// initial equation
//   p = -2;
// equation
//   if p > 0 then
//     x = 1;
//   else
//     x = 2;
//   end if;
// end FF;
// exit: 0
// endResult
