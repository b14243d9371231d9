model DampedPendulum
  "A damped pendulum released at 1 rad: its linearization depends on where it is"
  parameter Real L = 1 "length [m]";
  parameter Real g = 9.81 "gravity [m/s2]";
  parameter Real d = 0.5 "damping per unit inertia [1/s]";
  Real theta(start = 1, fixed = true) "angle [rad]";
  Real w(start = 0, fixed = true) "angular velocity [rad/s]";
equation
  der(theta) = w;
  der(w) = -g / L * sin(theta) - d * w;
end DampedPendulum;
