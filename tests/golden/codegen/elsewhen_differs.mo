// vmtc: --dump=cpp -m ElsewhenDiffers
// Every branch of a when-equation must assign the same variables (MLS 8.3.5.2).
model ElsewhenDiffers
  Real x(start = 0, fixed = true);
  discrete Real a(start = 0), b(start = 0);
equation
  der(x) = 1;
  when x > 1 then
    a = 1;
    b = 1;
  elsewhen x > 2 then
    a = 2;
  end when;
end ElsewhenDiffers;

// Result:
// codegen/elsewhen_differs.mo:11:12: error[S001]: this elsewhen-branch and the when-branch at line 8 assign different variables ('b' is assigned in only one of them); MLS 8.3.5.2 requires the same set
//  11 |   elsewhen x > 2 then
//     |            ^~~~~
// 1 error found
// exit: 1
// endResult
