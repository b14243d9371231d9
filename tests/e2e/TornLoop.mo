// A nonlinear algebraic loop (the golden structure/tearing.mo) simulated: the solver iterates on
// the tear unknown a alone, besides the state x that integrates it.
model TornLoop
  Real a(start = 0), b, c;
  Real x(start = 0, fixed = true);
equation
  der(x) = a;
  a = b + sin(time);
  b = 2 * c - 1;
  c = a * a / 4 + 0.1;
  annotation(experiment(StopTime = 2, Interval = 0.1, Tolerance = 1e-10));
end TornLoop;
