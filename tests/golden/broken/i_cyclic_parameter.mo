// vmtc: flatten -m CyclicParameter
// Parameters whose declaration equations depend on each other, used as a dimension.
model CyclicParameter
  parameter Integer n = m + 1;
  parameter Integer m = n - 1;
  Real x[n];
end CyclicParameter;

// Result:
// broken/i_cyclic_parameter.mo:4:21: error[I002]: the value of 'n' depends on itself
//  4 |   parameter Integer n = m + 1;
//    |                     ^
// help: break the cycle of declaration equations
// 1 error found
// exit: 1
// endResult
