// vmtc: flatten -m WhenBranches
// The branches of a when-equation assign different variables (MLS 8.3.5.2: every branch must
// have the same component references on the left-hand side).
model WhenBranches
  discrete Real a(start = 0, fixed = true);
  discrete Real b(start = 0, fixed = true);
equation
  when time > 1 then
    a = 1;
    b = 2;
  elsewhen time > 2 then
    a = 3;
  end when;
end WhenBranches;

// Result:
// broken/t_when_branches.mo:11:3: error[T024]: this elsewhen branch assigns {a} but the first branch assigns {a, b}
//  11 |   elsewhen time > 2 then
//     |   ^
// help: every branch of a when-equation must assign the same variables (MLS 8.3.5.2)
// 1 error found
// exit: 1
// endResult
