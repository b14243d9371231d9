// vmtc: flatten -m SizeMismatch
// The two sides of an array equation have different sizes (MLS 10.6).
model SizeMismatch
  Real x[3];
equation
  x = {1, 2};
end SizeMismatch;

// Result:
// broken/t_size_mismatch.mo:6:3: error[T012]: the two sides of this equation have different sizes: [3] and [2]
//  6 |   x = {1, 2};
//    |   ^~~~~~~~~~
// help: both sides of an equation must have the same dimensions (MLS 10.6)
// 1 error found
// exit: 1
// endResult
