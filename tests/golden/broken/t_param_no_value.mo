// vmtc: flatten -m ParamNoValue
// A parameter without value used as an array dimension.
model ParamNoValue
  parameter Integer n;
  Real x[n];
end ParamNoValue;

// Result:
// broken/t_param_no_value.mo:4:21: error[T009]: parameter 'n' has no value
//  4 |   parameter Integer n;
//    |                     ^
// help: give it a declaration equation ('= value') or a modification where it is used
// 1 error found
// exit: 1
// endResult
