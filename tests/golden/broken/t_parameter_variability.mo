// vmtc: flatten -m V
// MLS 3.8: a parameter binding may use only parameters and constants.
model V
  Real x = time;
  parameter Real p = x;
  constant Real c = p;
  parameter Real q = time;
end V;

// Result:
// broken/t_parameter_variability.mo:5:22: error[T022]: parameter 'p' depends on 'x', which changes during simulation
//  5 |   parameter Real p = x;
//    |                      ^
// help: a parameter's value may use only parameters and constants (MLS 3.8)
// broken/t_parameter_variability.mo:6:21: error[T022]: constant 'c' depends on 'p', a parameter
//  6 |   constant Real c = p;
//    |                     ^
// help: a constant's value may use only constants (MLS 3.8)
// broken/t_parameter_variability.mo:7:22: error[T022]: parameter 'q' depends on 'time', which changes during simulation
//  7 |   parameter Real q = time;
//    |                      ^~~~
// help: a parameter's value may use only parameters and constants (MLS 3.8)
// 3 errors found
// exit: 1
// endResult
