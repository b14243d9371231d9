// vmtc: flatten -m Experiment
// The experiment annotation of the simulated model is kept on the flat model; other annotations
// are dropped.
model Experiment
  Real x(start = 1) annotation(Dialog(group = "states"));
equation
  der(x) = -x;
  annotation(experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-8),
             Documentation(info = "<html>text</html>"));
end Experiment;

// Result:
// class Experiment
//   Real x(start = 1);
// equation
//   der(x) = -x;
//   annotation(experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-08));
// end Experiment;
// exit: 0
// endResult
