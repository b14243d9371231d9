// vmtc: flatten -m BuiltinArgCount
// A built-in function called with the wrong number of arguments.
model BuiltinArgCount
  Real y = sin(time, 2);
end BuiltinArgCount;

// Result:
// broken/t_builtin_arg_count.mo:4:12: error[T016]: 'sin' takes 1 argument, but 2 are given
//  4 |   Real y = sin(time, 2);
//    |            ^~~~~~~~~~~~
// 1 error found
// exit: 1
// endResult
