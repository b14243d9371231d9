// vmtc: flatten -m ForNested
// Nested for-equations and a for-equation with two iterators over a matrix; a for-equation
// indexing a component array with the iterator is unrolled.
model Cell
  Real x;
end Cell;

model ForNested
  parameter Integer n = 2;
  Real A[n, 3];
  Real B[2, 2];
  Cell c[n];
equation
  for i in 1:n loop
    for j in 1:3 loop
      A[i, j] = i + j;
    end for;
  end for;
  for i in 1:2, j in 1:2 loop
    B[i, j] = i * j;
  end for;
  for i in 1:n loop
    c[i].x = i;
  end for;
end ForNested;

// Result:
// class ForNested
//   parameter Integer n = 2;
//   Real A[2, 3];
//   Real B[2, 2];
//   Real c[1].x;
//   Real c[2].x;
// equation
//   for i in 1:2 loop
//     for j in 1:3 loop
//       A[i, j] = i + j;
//     end for;
//   end for;
//   for i in 1:2, j in 1:2 loop
//     B[i, j] = i * j;
//   end for;
//   c[1].x = 1;
//   c[2].x = 2;
// end ForNested;
// exit: 0
// endResult
