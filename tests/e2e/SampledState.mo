// The same counter beside a state, so that IDA integrates between the sample instants; the last
// instant falls on the stop time.
model SampledState
  discrete Integer n(start = 5);
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  when sample(0, 0.1) then
    n = pre(n) + 1;
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.25));
end SampledState;
