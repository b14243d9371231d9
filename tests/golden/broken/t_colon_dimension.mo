// vmtc: flatten -m ColonDimension
// A ':' dimension without a declaration equation to take the size from.
model ColonDimension
  Real x[:];
end ColonDimension;

// Result:
// broken/t_colon_dimension.mo:4:10: error[T003]: the size of ':' in 'x' cannot be determined
//  4 |   Real x[:];
//    |          ^
// help: give the dimension explicitly, or a declaration equation with an array value
// 1 error found
// exit: 1
// endResult
