// vmtc: flatten -m FunctionEquation
// A function with an equation section (MLS 12.2: a function computes with an algorithm section
// or an external clause; it contains no equations).
function g
  input Real x;
  output Real y;
equation
  y = x;
end g;
model FunctionEquation
  Real y = g(1);
end FunctionEquation;

// Result:
// broken/t_function_equation.mo:8:3: error[T021]: function 'g' has an equation section
//  8 |   y = x;
//    |   ^~~~~
// help: functions compute with algorithm sections only (MLS 12.2)
// 1 error found
// exit: 1
// endResult
