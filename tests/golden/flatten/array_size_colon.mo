// vmtc: flatten -m Sz
// A parameter matrix with a ":" dimension sized from its binding, size() in a parameter, a
// dimension and a for range (all evaluated), and end in a row slice.
model Sz
  parameter Real tab[:, 2] = [0, 1; 1, 2; 2, 4];
  parameter Integer n = size(tab, 1);
  Real y[n];
  Real z[size(tab, 2)];
equation
  for i in 1:size(tab, 1) loop
    y[i] = tab[i, 2] * time;
  end for;
  z = tab[end, :];
end Sz;

// Result:
// class Sz
//   parameter Real tab[3, 2] = [0, 1; 1, 2; 2, 4];
//   parameter Integer n = size(tab, 1);
//   Real y[3];
//   Real z[2];
// equation
//   for i in 1:3 loop
//     y[i] = tab[i, 2] * time;
//   end for;
//   z = tab[3, :];
// end Sz;
// exit: 0
// endResult
