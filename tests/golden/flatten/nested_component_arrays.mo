// vmtc: flatten -m Nest
// Modifications of nested component arrays (MLS 7.2.5): a nested array value is split first by
// the outer index, then by the inner one; a parameter array is split into ks[i]; an each inside a
// nested modification gives every element the value, and an each on the outer modification
// (s[2](each c(k = {1, 2, 3}))) gives every s[i] the whole modification, split over c[3].
model Cell
  parameter Real k = 0;
end Cell;
model Row
  Cell c[3];
end Row;
model Nest
  parameter Real ks[3] = {7, 8, 9};
  Row r[2](c(k = {{1, 2, 3}, {4, 5, 6}}));
  Row s[2](each c(k = {1, 2, 3}));
  Cell t[3](k = ks);
  Row u[2](c(each k = 5));
end Nest;

// Result:
// class Nest
//   parameter Real ks[3] = {7, 8, 9};
//   parameter Real r[1].c[1].k = 1;
//   parameter Real r[1].c[2].k = 2;
//   parameter Real r[1].c[3].k = 3;
//   parameter Real r[2].c[1].k = 4;
//   parameter Real r[2].c[2].k = 5;
//   parameter Real r[2].c[3].k = 6;
//   parameter Real s[1].c[1].k = 1;
//   parameter Real s[1].c[2].k = 2;
//   parameter Real s[1].c[3].k = 3;
//   parameter Real s[2].c[1].k = 1;
//   parameter Real s[2].c[2].k = 2;
//   parameter Real s[2].c[3].k = 3;
//   parameter Real t[1].k = ks[1];
//   parameter Real t[2].k = ks[2];
//   parameter Real t[3].k = ks[3];
//   parameter Real u[1].c[1].k = 5;
//   parameter Real u[1].c[2].k = 5;
//   parameter Real u[1].c[3].k = 5;
//   parameter Real u[2].c[1].k = 5;
//   parameter Real u[2].c[2].k = 5;
//   parameter Real u[2].c[3].k = 5;
// end Nest;
// exit: 0
// endResult
