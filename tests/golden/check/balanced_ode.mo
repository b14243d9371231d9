// vmtc: check -m BalancedOde
// Hand count: unknowns x, v, y = 3 (k is a parameter); equations 3; der() of x and v gives 2 state
// candidates. Balanced.
model BalancedOde
  parameter Real k = 1;
  Real x(start = 1);
  Real v;
  output Real y;
equation
  der(x) = v;
  der(v) = -k * x;
  y = x + v;
end BalancedOde;

// Result:
// model BalancedOde
//   variables:        4 scalars (3 unknowns, 0 top-level inputs, 1 parameters, 0 constants)
//   state candidates: 2
//   equations:        3 (0 initial)
//   balanced:         yes
// exit: 0
// endResult
