// vmtc: flatten -m WholeArrayAccess
// Accessing a field of a whole component array (c.x for c[3]) is outside the subset.
model Cell
  Real x = 1;
end Cell;

model WholeArrayAccess
  Cell c[3];
  Real s = sum(c.x);
end WholeArrayAccess;

// Result:
// broken/u_whole_array_access.mo:9:16: error[U001]: not supported: accessing 'x' of a whole component array
//  9 |   Real s = sum(c.x);
//    |                ^~~
// help: subscript the array, e.g. a[i].x inside a for-equation
// 1 error found
// exit: 1
// endResult
