// vmtc: flatten -m BuiltinArrays
// Array built-ins (MLS 10.3): size, ndims, zeros, ones, fill, identity, transpose, cat, sum,
// scalar, vector, matrix, and reductions with an iterator.
model BuiltinArrays
  parameter Real A[2, 2] = identity(2);
  Real v[3] = cat(1, {1, 2}, {time});
  Real s = sum(v) + scalar({{time}}) + size(A, 1) + ndims(A);
  Real w[3] = vector([1; 2; 3]);
  Real M[2, 1] = matrix({1, 2});
  Real z[2, 3] = zeros(2, 3) + ones(2, 3) + fill(0.5, 2, 3);
  Real T[2, 2] = transpose(A);
  Real p = product({1, 2, 3});
  Real q = sum(i * v[i] for i in 1:3);
end BuiltinArrays;

// Result:
// class BuiltinArrays
//   parameter Real A[2, 2] = identity(2);
//   Real v[3] = cat(1, {1, 2}, {time});
//   Real s = sum(v) + scalar({{time}}) + size(A, 1) + ndims(A);
//   Real w[3] = vector([1; 2; 3]);
//   Real M[2, 1] = matrix({1, 2});
//   Real z[2, 3] = zeros(2, 3) + ones(2, 3) + fill(0.5, 2, 3);
//   Real T[2, 2] = transpose(A);
//   Real p = product({1, 2, 3});
//   Real q = sum(i * v[i] for i in 1:3);
// end BuiltinArrays;
// exit: 0
// endResult
