// vmtc: flatten -m ExprArrays
// Array constructors {..}, matrix constructors [a, b; c, d], ranges with a step, indexing,
// slicing, 'end' (replaced by the dimension size) and a constructor with an iterator.
model ExprArrays
  Real m[2, 2] = [1, 2; 3, 4];
  Real v[4] = {1, 2, 3, 4};
  Real r[3] = 1:2:5;
  Real s[2] = v[2:3];
  Real t = v[end];
  Real u[2] = m[:, 1];
  Real w = m[end, end - 1];
  Real q[3] = {i ^ 2 for i in 1:3};
  Real row[1, 2] = [5, 6];
end ExprArrays;

// Result:
// class ExprArrays
//   Real m[2, 2] = [1, 2; 3, 4];
//   Real v[4] = {1, 2, 3, 4};
//   Real r[3] = 1:2:5;
//   Real s[2] = v[2:3];
//   Real t = v[4];
//   Real u[2] = m[:, 1];
//   Real w = m[2, 2 - 1];
//   Real q[3] = {i ^ 2 for i in 1:3};
//   Real row[1, 2] = [5, 6];
// end ExprArrays;
// exit: 0
// endResult
