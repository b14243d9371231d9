// A when-condition on a variable that dynamic state selection computes as an algebraic unknown
// (x, from x^2 + y^2 = L^2 while y is the state near the bottom): each crossing of x < 0 must
// count once, although the consistent values after the event put x back at +1e-16.
model PendulumCrossings
  parameter Real L = 1, g = 9.81;
  Real x(start = 0.6, fixed = true), y(start = -0.8), vx(start = 0, fixed = true), vy, F;
  Integer n(start = 0, fixed = true);
equation
  der(x) = vx;
  der(y) = vy;
  der(vx) = -x * F / L;
  der(vy) = -y * F / L - g;
  x ^ 2 + y ^ 2 = L ^ 2;
  when x < 0 then
    n = pre(n) + 1;
  end when;
  annotation(experiment(StopTime = 10, Interval = 0.01, Tolerance = 1e-8));
end PendulumCrossings;
