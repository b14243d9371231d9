// vmtc: flatten -m Variability
// constant, parameter and discrete prefixes; a model constant stays a named flat variable (only
// package constants are folded); discrete changes only in when-equations (MLS 4.5).
model Variability
  constant Integer n = 3;
  parameter Real p = n * 2;
  discrete Real d(start = 0);
  Real x;
equation
  when sample(0, 0.1) then
    d = pre(d) + p;
  end when;
  x = n + p;
end Variability;

// Result:
// class Variability
//   constant Integer n = 3;
//   parameter Real p = n * 2;
//   discrete Real d(start = 0);
//   Real x;
// equation
//   when sample(0, 0.1) then
//     d = pre(d) + p;
//   end when;
//   x = n + p;
// end Variability;
// exit: 0
// endResult
