// vmtc: flatten -m SliceMods
// A non-each modification of a component array by a slice or a column of a parameter array: element
// i of the value goes to element i (MLS 7.2.5; was B31): c[1].k = ks[2] = 2, c[2].k = ks[3] = 3,
// d[1].k = M[1, 1] = 1, d[2].k = M[2, 1] = 3.
model Cell
  parameter Real k = 0;
end Cell;
model SliceMods
  parameter Real ks[4] = {1, 2, 3, 4};
  parameter Real M[2, 2] = {{1, 2}, {3, 4}};
  Cell c[2](k = ks[2:3]);
  Cell d[2](k = M[:, 1]);
end SliceMods;

// Result:
// class SliceMods
//   parameter Real ks[4] = {1, 2, 3, 4};
//   parameter Real M[2, 2] = {{1, 2}, {3, 4}};
//   parameter Real c[1].k = 2.0;
//   parameter Real c[2].k = 3.0;
//   parameter Real d[1].k = 1.0;
//   parameter Real d[2].k = 3.0;
// end SliceMods;
// exit: 0
// endResult
