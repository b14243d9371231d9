// vmtc: check -m AlgorithmInitialCount
// Hand count: unknowns x, v, k = 3; equations der(x), der(v) and the when-equation for k = 3.
// The initial algorithm assigns x and v: 2 initial equations (MLS 11.1.2, 8.6). Its
// initialization: the two conditions fix both states.
model AlgorithmInitialCount
  Real x(start = 1);
  Real v;
  discrete Real k(start = 1);
initial algorithm
  x := x + 1;
  v := 3 * x + k;
equation
  der(x) = v;
  der(v) = -x;
  when time > 10 then
    k = 0;
  end when;
end AlgorithmInitialCount;

// Result:
// model AlgorithmInitialCount
//   variables:        3 scalars (3 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 2
//   equations:        3 (2 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           2: x, v
//   dummy derivatives: 0: none
//   blocks:           3 (3 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   2 conditions (2 given, 0 states at their start values), solved as a system
// exit: 0
// endResult
