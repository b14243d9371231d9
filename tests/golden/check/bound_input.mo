// vmtc: check -m BoundInput
// A top-level input bound by its declaration (here through a modification of an extended
// model) is given by that equation, not from outside: one unknown and one equation (MLS 4.4.3,
// 4.7), so the model is balanced with u = sin(time) and y = 2 u.
model BoundInputBase
  input Real u;
  Real y = 2 * u;
end BoundInputBase;

model BoundInput
  extends BoundInputBase(u = sin(time));
end BoundInput;

// Result:
// model BoundInput
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           2 (2 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
