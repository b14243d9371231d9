// An error-level assertion that fails during the run: the run ends with exit code 1, its message
// and the time, and the result file keeps every point before the failure.
model FailingAssert
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  assert(x < 0.7, "x exceeded 0.7");
  annotation(experiment(StopTime = 1, Interval = 0.05));
end FailingAssert;
