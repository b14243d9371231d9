// vmtc: --dump=blt -m AlgorithmInputs
// What the function generated for an algorithm section reads (MLS 11.1.2). Its inputs are what
// the statements read from the model: x, time, the relation x > 0.5 (evaluated by the model, so
// it has its state event) and der(x). Its outputs y, s, n, m are initialized where the
// statements may read them before assigning them or may leave them unassigned: s (read by
// s := s + ...) from its start value, the parameter s.start (bound to 3, changed by
// -p s.start=...), the Integer n (assigned only if x > 0.5) from pre(n), and m (read in the
// loop) from the default start value 0. y is assigned first, so it needs no initial value. Each
// output has its own function (flatten/FunctionOutputs).
model AlgorithmInputs
  Real x(start = 1, fixed = true);
  Real y;
  Real s(start = 3);
  Integer n(start = 7);
  Real m;
algorithm
  y := 2 * x + time;
  s := s + der(x);
  if x > 0.5 then
    n := 1;
  end if;
  for i in 1:2 loop
    m := m + i * y;
  end for;
equation
  der(x) = -x;
end AlgorithmInputs;

// Result:
// blt of AlgorithmInputs: 5 blocks
//   1: der(x) := -x  // line 26
//   2: y := AlgorithmInputs$algorithm1(x, time, der(x), x > 0.5, s.start, pre(n), 0.0)  // line 16
//   3: s := AlgorithmInputs$algorithm1$output2(x, time, der(x), x > 0.5, s.start, pre(n), 0.0)  // line 16
//   4: n := AlgorithmInputs$algorithm1$output3(x, time, der(x), x > 0.5, s.start, pre(n), 0.0)  // line 16
//   5: m := AlgorithmInputs$algorithm1$output4(x, time, der(x), x > 0.5, s.start, pre(n), 0.0)  // line 16
// exit: 0
// endResult
