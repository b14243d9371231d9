// vmtc: flatten -m BoolDims
// Boolean as an array dimension and as a for range (MLS 10.1, 8.3.2.1): x[Boolean] has two
// elements, x[false] is x[1] and x[true] is x[2]; the loop runs over false, then true.
model BoolDims
  Real x[Boolean];
  Real y;
equation
  for b in Boolean loop
    x[b] = if b then 1 else 0;
  end for;
  y = x[true] - x[false];
end BoolDims;

// Result:
// class BoolDims
//   Real x[2];
//   Real y;
// equation
//   x[1] = if false then 1 else 0;
//   x[2] = if true then 1 else 0;
//   y = x[2] - x[1];
// end BoolDims;
// exit: 0
// endResult
