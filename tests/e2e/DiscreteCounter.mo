// A model without continuous unknowns: a counter advanced at every sample instant, from its
// start value 5 (the instants 0, 0.1, ..., 1 include the start and the stop time).
model DiscreteCounter
  discrete Integer n(start = 5);
equation
  when sample(0, 0.1) then
    n = pre(n) + 1;
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.25));
end DiscreteCounter;
