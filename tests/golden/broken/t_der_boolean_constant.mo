// vmtc: flatten -m DerBoolean
// der() of a Boolean constant is still an error (MLS 3.7.4 needs a Real expression), although
// der() of a numeric constant is zero (flatten/der_constant).
model DerBoolean
  Real x;
equation
  x = der(true);
end DerBoolean;

// Result:
// broken/t_der_boolean_constant.mo:7:7: error[T017]: der() needs a variable or an expression of variables
//  7 |   x = der(true);
//    |       ^~~~~~~~~
// 1 error found
// exit: 1
// endResult
