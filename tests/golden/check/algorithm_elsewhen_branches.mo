// vmtc: check -m AlgorithmElsewhenBranches
// The branches of a when-statement may assign different variables (MLS 11.2.7, unlike those of a
// when-equation, 8.3.5.2): every branch computes up and down from their pre() values, so the one
// a branch does not assign keeps its value. Counts: up, down, x; the section is 2 equations.
model AlgorithmElsewhenBranches
  discrete Integer up(start = 0);
  discrete Integer down(start = 0);
  Real x(start = 0, fixed = true);
algorithm
  when x > 0.5 then
    up := pre(up) + 1;
  elsewhen x < -0.5 then
    down := pre(down) + 1;
  end when;
equation
  der(x) = cos(time);
end AlgorithmElsewhenBranches;

// Result:
// model AlgorithmElsewhenBranches
//   variables:        3 scalars (3 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        3 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           1: x
//   dummy derivatives: 0: none
//   blocks:           3 (3 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   1 conditions (1 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
