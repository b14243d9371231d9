// vmtc: check -m DV
// Hand count: unknowns x[3], y, z = 5; equations der(x) = {..} 3, der(y) 1, z 1 = 5. der() of an
// array and of an expression (z = der(x[1] + y) = der(x[1]) + der(y)): states x[1..3] and y, all
// five blocks explicit.
model DV
  Real x[3](each start = 0);
  Real y;
  Real z;
equation
  der(x) = {1, 2, 3};
  der(y) = sum(x);
  z = der(x[1] + y);
end DV;

// Result:
// model DV
//   variables:        5 scalars (5 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 4
//   equations:        5 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           4: x[1], x[2], x[3], y
//   dummy derivatives: 0: none
//   blocks:           5 (5 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   4 conditions (0 given, 4 states at their start values), start values of the states
// exit: 0
// endResult
