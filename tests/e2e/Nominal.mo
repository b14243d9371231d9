// A state of nanometre magnitude: with its nominal attribute the absolute tolerance scales to it
// (rtol * nominal); with the default of rtol * 1 the solution would be lost in the tolerance.
model Nominal
  Real x(start = 1e-9, fixed = true, nominal = 1e-9) "position [m]";
equation
  der(x) = -x;
  annotation(experiment(StopTime = 3, Interval = 0.1, Tolerance = 1e-6));
end Nominal;
