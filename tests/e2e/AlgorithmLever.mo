// An algorithm section in a high-index system: the lever position x2 = 2 x1 + 1 is computed by
// an algorithm, and the masses make the system index 3, so index reduction differentiates the
// section twice through the derivatives generated from its function body.
model AlgorithmLever
  parameter Real m1 = 1;
  parameter Real m2 = 1;
  parameter Real F = 1;
  Real x1(start = 0, fixed = true);
  Real v1(start = 0, fixed = true);
  Real x2;
  Real v2;
  Real f;
algorithm
  x2 := 2 * x1;
  x2 := x2 + 1;
equation
  der(x1) = v1;
  der(x2) = v2;
  m1 * der(v1) = F - 2 * f;
  m2 * der(v2) = f;
  annotation(experiment(StopTime = 1, Interval = 0.1));
end AlgorithmLever;
