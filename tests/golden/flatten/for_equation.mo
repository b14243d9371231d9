// vmtc: flatten -m ForEquation
// for-equations over a range with a parameter bound and over an array literal stay loops, with the
// range evaluated (MLS 8.3.3).
model ForEquation
  parameter Integer n = 3;
  Real x[n];
  Real y[3];
equation
  for i in 1:n loop
    x[i] = i * time;
  end for;
  for j in {3, 1, 2} loop
    y[j] = j;
  end for;
end ForEquation;

// Result:
// class ForEquation
//   parameter Integer n = 3;
//   Real x[3];
//   Real y[3];
// equation
//   for i in 1:3 loop
//     x[i] = i * time;
//   end for;
//   for j in {3, 1, 2} loop
//     y[j] = j;
//   end for;
// end ForEquation;
// exit: 0
// endResult
