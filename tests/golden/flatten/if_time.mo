// vmtc: flatten -m IfTime
// An if-equation whose conditions depend on time stays in the flat model with all its branches.
model IfTime
  Real x;
equation
  if time < 1 then
    x = 0;
  elseif time < 2 then
    x = time - 1;
  else
    x = 1;
  end if;
end IfTime;

// Result:
// class IfTime
//   Real x;
// equation
//   if time < 1 then
//     x = 0;
//   elseif time < 2 then
//     x = time - 1;
//   else
//     x = 1;
//   end if;
// end IfTime;
// exit: 0
// endResult
