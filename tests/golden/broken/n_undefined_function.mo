// vmtc: flatten -m UndefinedFunction
// A call of a function that does not exist, close to a built-in name.
model UndefinedFunction
  Real y = sqr(time);
end UndefinedFunction;

// Result:
// broken/n_undefined_function.mo:4:12: error[N001]: undefined function 'sqr'
//  4 |   Real y = sqr(time);
//    |            ^~~~~~~~~
// help: did you mean 'sqrt'?
// 1 error found
// exit: 1
// endResult
