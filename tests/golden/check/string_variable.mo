// vmtc: check -m S
// A String variable is a discrete-time unknown with its declaration equation (MLS 3.8.4, 4.7):
// 2 unknowns (s, x), 2 equations. Structural analysis: x = 1 is a constant alias, s = "a" the one
// explicit block.
model S
  String s = "a";
  Real x = 1;
end S;

// Result:
// model S
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         yes
//   aliases removed:  1
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           1 (1 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
