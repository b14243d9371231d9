// vmtc: flatten -m Z0
// Zero-size arrays (MLS 10.1): a component array and a variable array of size n = 0; the
// for-equation over the empty range 1:0 generates nothing; sum() of an empty array stays.
connector Pin
  Real v;
  flow Real i;
end Pin;
model Cell
  parameter Real k = 1;
  Real x = k;
  Pin p;
end Cell;
model Z0
  parameter Integer n = 0;
  Cell c[n];
  Real y[n];
  Real s = sum(y);
equation
  for i in 1:n loop
    y[i] = c[i].x;
  end for;
end Z0;

// Result:
// class Z0
//   parameter Integer n = 0;
//   Real y[0];
//   Real s = sum(y);
// end Z0;
// exit: 0
// endResult
