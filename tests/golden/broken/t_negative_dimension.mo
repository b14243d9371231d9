// vmtc: flatten -m NegativeDimension
// An array dimension that evaluates to a negative number.
model NegativeDimension
  parameter Integer n = 2;
  Real x[n - 3];
end NegativeDimension;

// Result:
// broken/t_negative_dimension.mo:5:10: error[T003]: array dimension is negative (-1)
//  5 |   Real x[n - 3];
//    |          ^~~~~
// 1 error found
// exit: 1
// endResult
