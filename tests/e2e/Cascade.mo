// A cascade of first-order lags, x1' = -x1 and x[i]' = x[i-1] - x[i], from x1 = 1, x[i] = 0.
model Cascade
  parameter Integer n = 10;
  Real x1(start = 1, fixed = true);
  Real x[n - 1](each start = 0, each fixed = true);
equation
  der(x1) = -x1;
  der(x[1]) = x1 - x[1];
  for i in 2:n - 1 loop
    der(x[i]) = x[i - 1] - x[i];
  end for;
  annotation(experiment(StopTime = 5, Interval = 0.05, Tolerance = 1e-8));
end Cascade;
