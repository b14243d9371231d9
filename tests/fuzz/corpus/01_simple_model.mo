model Decay "exponential decay"
  parameter Real k = 0.5 "rate";
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
  annotation(experiment(StopTime = 10));
end Decay;
