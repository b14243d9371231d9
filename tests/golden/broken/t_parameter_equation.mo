// vmtc: flatten -m ParameterEquation
// An equation for a parameter in an equation section (MLS 4.5, 8.6: a parameter gets its value
// from its binding, or with fixed = false from an initial equation; it is not an unknown).
model ParameterEquation
  parameter Real p;
  Real x;
equation
  p = 2;
  x = p * time;
end ParameterEquation;

// Result:
// broken/t_parameter_equation.mo:8:3: error[T025]: this equation involves only parameters and constants, no variable
//  8 |   p = 2;
//    |   ^~~~~
// help: a parameter gets its value from its declaration equation, or with fixed = false from an initial equation (MLS 4.5, 8.6)
// 1 error found
// exit: 1
// endResult
