// vmtc: flatten -m IfBranches
// An if-equation with a non-parameter condition needs the same number of equations in each
// branch (MLS 8.3.4).
model IfBranches
  Real x;
  Real y;
equation
  if time > 1 then
    x = 1;
    y = 2;
  else
    x = 0;
  end if;
end IfBranches;

// Result:
// broken/t_if_branches.mo:11:3: error[T019]: the branches of this if-equation have different numbers of equations (2 and 1)
//  11 |   else
//     |   ^
// help: an if-equation with a non-parameter condition needs the same number of equations in every branch (MLS 8.3.4)
// 1 error found
// exit: 1
// endResult
