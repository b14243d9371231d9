// vmtc: flatten -m ImplicitRange
// A for-loop without 'in' (implicit iteration range, MLS 8.3.2.2) is outside the subset.
model ImplicitRange
  Real x[3];
equation
  for i loop
    x[i] = i;
  end for;
end ImplicitRange;

// Result:
// broken/u_implicit_range.mo:6:7: error[U001]: not supported: implicit iteration range
//  6 |   for i loop
//    |       ^
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
