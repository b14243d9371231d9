// Series RLC circuit switched onto a constant source at t = 0 (underdamped: R/(2L) < 1/sqrt(LC)).
model RLCSeries
  parameter Real R = 10, L = 0.1, C = 1e-3, V = 10;
  Real i(start = 0, fixed = true) "loop current";
  Real vC(start = 0, fixed = true) "capacitor voltage";
  Real vR, vL;
equation
  vR = R * i;
  L * der(i) = vL;
  C * der(vC) = i;
  V = vR + vL + vC;
  annotation(experiment(StopTime = 0.1, Interval = 0.0005, Tolerance = 1e-8));
end RLCSeries;
