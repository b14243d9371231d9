// vmtc: flatten -m DerConstant
// der() of a constant or parameter expression is zero (MLS 3.7.4): der(2.0), der(p) and
// der({1, 2} * p) flatten to 0.0 of the expression's shape.
model DerConstant
  parameter Real p = 3;
  Real x;
  Real y;
  Real z[2];
equation
  x = der(2.0) + time;
  y = der(p) + x;
  z = der({1, 2} * p) + {x, y};
end DerConstant;

// Result:
// class DerConstant
//   parameter Real p = 3;
//   Real x;
//   Real y;
//   Real z[2];
// equation
//   x = 0.0 + time;
//   y = 0.0 + x;
//   z = {0.0, 0.0} + {x, y};
// end DerConstant;
// exit: 0
// endResult
