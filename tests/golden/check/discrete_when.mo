// vmtc: check -m DiscreteWhen
// Hand count: unknowns x, d, n, b = 4 (discrete variables are unknowns too); equations: der(x) = d,
// b = x > 1 and the 2 equations of the when-equation = 4; 1 state candidate (x). Balanced.
// Structural analysis: no aliases (the when-equations are discrete), state x, 4 explicit blocks.
model DiscreteWhen
  Real x(start = 0);
  discrete Real d(start = 0);
  Integer n(start = 0);
  Boolean b;
equation
  der(x) = d;
  b = x > 1;
  when sample(0, 0.5) then
    d = pre(d) + 1;
    n = pre(n) + 1;
  end when;
end DiscreteWhen;

// Result:
// model DiscreteWhen
//   variables:        4 scalars (4 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        4 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           1: x
//   dummy derivatives: 0: none
//   blocks:           4 (4 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   1 conditions (0 given, 1 states at their start values), start values of the states
// exit: 0
// endResult
