// vmtc: --dump=blt -m HiddenUnknown
// y occurs inside a relation: the slope of the residual in y is 1 everywhere, yet the residual
// is not 1 * y + residual(y = 0), so y is not solved explicitly but left to the solver.
model HiddenUnknown
  Real x(start = 2, fixed = true);
  Real y;
equation
  der(x) = -x;
  y + (if y > 0.5 then 1 else 0) = x;
end HiddenUnknown;

// Result:
// blt of HiddenUnknown: 2 blocks
//   1: der(x) := -x  // line 8
//   2: implicit, 1 equation for y
//      0 = y + (if y > 0.5 then 1.0 else 0.0) - x  // line 9
// exit: 0
// endResult
