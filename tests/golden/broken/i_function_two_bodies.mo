// vmtc: flatten -m TwoBodies
// A function with two algorithm sections (MLS 12.2: at most one algorithm section or one external
// clause).
function f
  input Real x;
  output Real y;
algorithm
  y := x;
algorithm
  y := 2 * y;
end f;
model TwoBodies
  Real y = f(time);
end TwoBodies;

// Result:
// broken/i_function_two_bodies.mo:10:3: error[I012]: function 'f' has more than one body
//  10 |   y := 2 * y;
//     |   ^~~~~~~~~~
// help: a function has at most one algorithm section or one external clause, not both (MLS 12.2)
// 1 error found
// exit: 1
// endResult
