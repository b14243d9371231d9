// vmtc: flatten -m TypeMismatch
// A Boolean equated to a Real (MLS 8.3.1).
model TypeMismatch
  Boolean b;
  Real x = time;
equation
  b = x + 1;
end TypeMismatch;

// Result:
// broken/t_type_mismatch.mo:7:3: error[T020]: the two sides of this equation have different types: Boolean and Real
//  7 |   b = x + 1;
//    |   ^~~~~~~~~
// help: both sides of an equation must have the same type (MLS 8.3.1)
// 1 error found
// exit: 1
// endResult
