// vmtc: flatten -m IfNoElse
// An if-equation with a non-parameter condition and no else branch (MLS 8.3.4).
model IfNoElse
  Real x;
equation
  if time > 1 then
    x = 1;
  end if;
end IfNoElse;

// Result:
// broken/t_if_no_else.mo:6:3: error[T019]: this if-equation has no else branch
//  6 |   if time > 1 then
//    |   ^
// help: add 'else' with the same number of equations (MLS 8.3.4)
// 1 error found
// exit: 1
// endResult
