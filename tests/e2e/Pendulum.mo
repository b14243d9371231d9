// Planar pendulum in Cartesian coordinates (index 3), released from the horizontal. No fixed choice
// of states works through a whole swing (x = 0 or y = 0 makes one of them singular): dynamic state
// selection switches between the two sets.
model Pendulum
  parameter Real L = 1, m = 1, g = 9.81;
  Real x(start = 1), y(start = 0), vx, vy, F;
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -x * F / L;
  m * der(vy) = -y * F / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
  annotation(experiment(StopTime = 10, Interval = 0.01, Tolerance = 1e-8));
end Pendulum;
