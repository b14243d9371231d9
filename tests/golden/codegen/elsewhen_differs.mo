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
// codegen/elsewhen_differs.mo:11:3: error[T024]: this elsewhen branch assigns {a} but the first branch assigns {a, b}
//  11 |   elsewhen x > 2 then
//     |   ^
// help: every branch of a when-equation must assign the same variables (MLS 8.3.5.2)
// 1 error found
// exit: 1
// endResult
