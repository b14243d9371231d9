// Two names of one variable (a = b), each with a fixed start: equal as compiled, so alias
// elimination keeps one; the other is checked when the simulation starts, so -p b.start=5
// cannot be silently ignored.
model AliasedStarts
  Real a(start = 1, fixed = true);
  Real b(start = 1, fixed = true);
equation
  der(a) = -a;
  a = b;
  annotation(experiment(StopTime = 1, Interval = 0.1));
end AliasedStarts;
