model SampledPI
  // A plant x' = -x + u driven by a sampled PI controller holding u between samples.
  parameter Real Ts = 0.1, k = 2, Ti = 0.5, r = 1;
  Real x(start = 0, fixed = true);
  discrete Real u(start = 0, fixed = true);
  discrete Real integral(start = 0, fixed = true);
equation
  der(x) = -x + u;
  when sample(0, Ts) then
    integral = pre(integral) + Ts / Ti * (r - x);
    u = k * (r - x + integral);
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.025, Tolerance = 1e-9));
end SampledPI;
