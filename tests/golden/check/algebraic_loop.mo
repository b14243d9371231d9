// vmtc: check -m AlgebraicLoop
// Hand count: unknowns x, y, z = 3; equations 3. Balanced. Structural analysis: x and y appear
// in both of the first two equations, so they form one algebraic loop of 2 equations (a linear
// system); z = x * y is then an explicit assignment: 2 blocks, 1 explicit.
model AlgebraicLoop
  Real x;
  Real y;
  Real z;
equation
  x + y = time;
  x - 2 * y = 1;
  z = x * y;
end AlgebraicLoop;

// Result:
// model AlgebraicLoop
//   variables:        3 scalars (3 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        3 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           2 (1 explicit assignments)
//   implicit system:  2 equations, 1 algebraic loops (largest 2), torn to 1 iteration variables
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
