// A continuous algorithm section inside the loop of a model (MLS 11.1.2): z is computed from x
// by statements and der(x) = -z, so x' = -(a x)^2. acc is read before it is assigned, so each
// evaluation starts it from its start value 10 (no memory: acc = 10 + y); s goes through a
// for-loop and an if-statement whose relation x > 0.5 has its state event. fast is 1 while
// y > 1.5, a relation on a value the section computes, which has its event too (at x = 0.75).
model AlgorithmLoop
  parameter Real a = 2;
  Real x(start = 1, fixed = true);
  Real y;
  Real z;
  Real s;
  Real acc(start = 10);
  Integer fast;
algorithm
  y := a * x;
  z := y ^ 2;
  s := 0;
  for i in 1:3 loop
    s := s + i * x;
  end for;
  if x > 0.5 then
    s := s + 1;
  end if;
  acc := acc + y;
  if y > 1.5 then
    fast := 1;
  else
    fast := 0;
  end if;
equation
  der(x) = -z;
  annotation(experiment(StopTime = 2, Interval = 0.05));
end AlgorithmLoop;
