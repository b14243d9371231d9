// vmtc: --dump=blt -m AlgorithmComputedRelation
// Relations in an algorithm section generate events (MLS 8.5), so the model evaluates them: y > 1
// reads y, which the section assigned 2 * x unconditionally before, so the model gets 2 * x > 1
// (with its zero-crossing). z is assigned in a for-loop, so z > 3 stays inside the function
// (no event: BUGS.md B37). Under noEvent() a relation has no event (MLS 3.7.4): the model
// evaluates noEvent(...) as written.
model AlgorithmComputedRelation
  Real x(start = 0, fixed = true);
  Real y;
  Real z;
  Integer n;
  Integer m;
  Real w;
algorithm
  y := 2 * x;
  if y > 1 then
    n := 1;
  else
    n := 0;
  end if;
  z := 0;
  for i in 1:2 loop
    z := z + x;
  end for;
  m := if z > 3 then 1 else 0;
  w := noEvent(if x > 0.5 then x else 0);
equation
  der(x) = 1;
end AlgorithmComputedRelation;

// Result:
// blt of AlgorithmComputedRelation: 6 blocks
//   1: der(x) := 1.0  // line 28
//   2: y := AlgorithmComputedRelation$algorithm1(x, (x * 2.0) > 1.0, noEvent(if x > 0.5 then x else 0.0))  // line 14
//   3: n := AlgorithmComputedRelation$algorithm1$output2(x, (x * 2.0) > 1.0, noEvent(if x > 0.5 then x else 0.0))  // line 14
//   4: z := AlgorithmComputedRelation$algorithm1$output3(x, (x * 2.0) > 1.0, noEvent(if x > 0.5 then x else 0.0))  // line 14
//   5: m := AlgorithmComputedRelation$algorithm1$output4(x, (x * 2.0) > 1.0, noEvent(if x > 0.5 then x else 0.0))  // line 14
//   6: w := AlgorithmComputedRelation$algorithm1$output5(x, (x * 2.0) > 1.0, noEvent(if x > 0.5 then x else 0.0))  // line 14
// exit: 0
// endResult
