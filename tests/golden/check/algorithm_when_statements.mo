// vmtc: check -m AlgorithmWhenStatements
// A state machine in when-statements (MLS 11.2.7). Hand count: unknowns count, on, level, x,
// crossings = 5; the first section assigns count, on and level (3 equations, MLS 11.1.2), the
// second crossings (1), der(x) = cos(time) is 1. Balanced. Each when-statement becomes a
// when-equation assigning the variables of its branches, so the structural analysis sees 4
// explicit assignments from the when-statements plus the state equation.
model AlgorithmWhenStatements
  discrete Integer count(start = 0);
  Boolean on(start = false);
  discrete Real level(start = 1);
  Real x(start = 0, fixed = true);
  discrete Integer crossings(start = 0);
algorithm
  when sample(0, 0.1) then
    count := pre(count) + 1;
    on := not pre(on);
    if on then
      level := 2 * level;
    else
      level := level - 1;
    end if;
  end when;
algorithm
  when x > 0.5 then
    crossings := pre(crossings) + 1;
  elsewhen x < 0.25 then
    crossings := pre(crossings) + 10;
  end when;
equation
  der(x) = cos(time);
end AlgorithmWhenStatements;

// Result:
// model AlgorithmWhenStatements
//   variables:        5 scalars (5 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        5 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            1 (0 equations differentiated)
//   states:           1: x
//   dummy derivatives: 0: none
//   blocks:           5 (5 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   1 conditions (1 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
