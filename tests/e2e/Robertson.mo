// Robertson's chemical kinetics as a DAE, the SUNDIALS idaRoberts_dns example.
model Robertson
  Real y1(start = 1, fixed = true), y2(start = 0, fixed = true), y3(start = 0);
equation
  der(y1) = -0.04 * y1 + 1e4 * y2 * y3;
  der(y2) = 0.04 * y1 - 1e4 * y2 * y3 - 3e7 * y2 ^ 2;
  0 = y1 + y2 + y3 - 1;
  annotation(experiment(StopTime = 400, Tolerance = 1e-6));
end Robertson;
