// vmtc: flatten -m UnknownNamedArg
// A named argument that is not an input of the function.
function f
  input Real gain;
  output Real y;
algorithm
  y := gain;
end f;

model UnknownNamedArg
  Real y = f(gian = 2);
end UnknownNamedArg;

// Result:
// broken/t_unknown_named_arg.mo:11:14: error[N003]: function 'f' has no input named 'gian'
//  11 |   Real y = f(gian = 2);
//     |              ^~~~~~~~
// help: its inputs are: gain
// 1 error found
// exit: 1
// endResult
