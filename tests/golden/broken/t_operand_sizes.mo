// vmtc: flatten -m OperandSizes
// Array operands whose sizes do not fit the operator (MLS 10.6): a 2-vector plus a 3-vector, a
// scalar plus an array with '+', a 2x3 matrix times a 2-vector, a division by an array.
model OperandSizes
  parameter Real u[2] = {1, 2};
  parameter Real v[3] = {1, 2, 3};
  parameter Real A[2, 3] = [1, 2, 3; 4, 5, 6];
  Real s[2] = u + v[1:2];
  Real a[2] = u + v;
  Real b[2] = 1 + u;
  Real c[2] = A * u;
  Real d[2] = u / u;
end OperandSizes;

// Result:
// broken/t_operand_sizes.mo:9:15: error[T027]: the operands of '+' have different sizes: [2] and [3]
//  9 |   Real a[2] = u + v;
//    |               ^~~~~
// help: array operators need operands of matching sizes (MLS 10.6)
// broken/t_operand_sizes.mo:10:15: error[T027]: '+' of a scalar and an array (scalar and [2]); write '.+' for element-wise
//  10 |   Real b[2] = 1 + u;
//     |               ^~~~~
// help: array operators need operands of matching sizes (MLS 10.6)
// broken/t_operand_sizes.mo:11:15: error[T027]: the sizes of the operands of '*' do not fit a matrix product: [2, 3] and [2]
//  11 |   Real c[2] = A * u;
//     |               ^~~~~
// help: array operators need operands of matching sizes (MLS 10.6)
// broken/t_operand_sizes.mo:12:15: error[T027]: '/' divides by an array ([2] and [2]); write './' for element-wise division
//  12 |   Real d[2] = u / u;
//     |               ^~~~~
// help: array operators need operands of matching sizes (MLS 10.6)
// 4 errors found
// exit: 1
// endResult
