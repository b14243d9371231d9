// vmtc: flatten -m WrongArgCount
// A user function called with more arguments than it has inputs (MLS 12.4.1).
function f
  input Real a;
  output Real y;
algorithm
  y := 2 * a;
end f;

model WrongArgCount
  Real y = f(time, 2);
end WrongArgCount;

// Result:
// broken/t_wrong_arg_count.mo:11:12: error[T016]: function 'f' takes 1 input, but 2 are given
//  11 |   Real y = f(time, 2);
//     |            ^~~~~~~~~~
// 1 error found
// exit: 1
// endResult
