// The Cartesian pendulum of Pendulum.mo started at the bottom (x = 0) with a speed of 5 m/s: the
// compiler's static choice of states (y, vy) is singular there, so the run must choose x, vx
// from the start; the swing (amplitude 105 degrees) passes the horizontal, where it switches back.
model PendulumSwing
  parameter Real L = 1, m = 1, g = 9.81;
  Real x(start = 0), y(start = -1), vx(start = 5), vy, F;
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -x * F / L;
  m * der(vy) = -y * F / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
  annotation(experiment(StopTime = 10, Interval = 0.01, Tolerance = 1e-8));
end PendulumSwing;
