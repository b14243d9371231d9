// vmtc: flatten -m NonIntegerDimension
// An array dimension must be an Integer (MLS 10.1).
model NonIntegerDimension
  parameter Real n = 2.5;
  Real x[n];
end NonIntegerDimension;

// Result:
// broken/t_nonint_dimension.mo:5:10: error[T004]: an array dimension must be an Integer, got 2.5
//  5 |   Real x[n];
//    |          ^
// 1 error found
// exit: 1
// endResult
