// vmtc: flatten -m FunctionDefaults
// Default input values, positional and named arguments (MLS 12.4.1).
function poly
  input Real x;
  input Real a = 1;
  input Real b = 0;
  output Real y;
algorithm
  y := a * x + b;
end poly;

model FunctionDefaults
  Real y1 = poly(time);
  Real y2 = poly(time, 2);
  Real y3 = poly(time, b = 3);
  Real y4 = poly(b = 1, x = time, a = 4);
end FunctionDefaults;

// Result:
// function poly
//   input Real x;
//   input Real a = 1;
//   input Real b = 0;
//   output Real y;
// algorithm
//   y := a * x + b;
// end poly;
//
// class FunctionDefaults
//   Real y1 = poly(time);
//   Real y2 = poly(time, 2);
//   Real y3 = poly(time, b = 3);
//   Real y4 = poly(b = 1, x = time, a = 4);
// end FunctionDefaults;
// exit: 0
// endResult
