// vmtc: flatten -m ArrayDims
// Array dimensions from literals, from parameter expressions and from ':' with a binding; an
// array of primitive type stays one array variable.
model ArrayDims
  parameter Integer n = 3;
  parameter Integer m = n - 1;
  Real a[2];
  Real b[n, m];
  parameter Real c[:] = {1, 2, 3, 4};
  Real[n] d;
equation
  a = {1, 2};
  b = zeros(n, m);
  d = c[1:3];
end ArrayDims;

// Result:
// class ArrayDims
//   parameter Integer n = 3;
//   parameter Integer m = n - 1;
//   Real a[2];
//   Real b[3, 2];
//   parameter Real c[4] = {1, 2, 3, 4};
//   Real d[3];
// equation
//   a = {1, 2};
//   b = zeros(n, m);
//   d = c[1:3];
// end ArrayDims;
// exit: 0
// endResult
