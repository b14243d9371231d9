// Two fixed start values that the equation y = 2 x makes redundant, and that contradict it:
// the initialization reports which one and ends the run with exit code 1.
model ContradictoryStarts
  Real x(start = 1, fixed = true);
  Real y(start = 3, fixed = true);
equation
  der(x) = -x;
  y = 2 * x;
end ContradictoryStarts;
