// A crank (angle phi, inertia J) driving a massless rod of length l to a slider of mass m on the
// x axis, from rest under a constant torque T. Closed kinematic loop, index 3; with no
// stateSelect, the states are chosen at run time among phi, beta, xs (and their speeds).
model SliderCrank
  parameter Real r = 0.1, l = 0.3, m = 1, J = 0.01, T = 1;
  Real phi(start = 0.1), w, xs, vs, beta, Fx, Fy;
equation
  der(phi) = w;
  der(xs) = vs;
  // rod end on the slider: crank pin + rod = slider position
  r * cos(phi) + l * cos(beta) = xs;
  r * sin(phi) - l * sin(beta) = 0;
  J * der(w) = T - r * (Fy * cos(phi) - Fx * sin(phi));
  m * der(vs) = Fx;
  // a massless rod carries force along itself, (Fx, Fy) parallel to (cos(beta), -sin(beta))
  Fy * cos(beta) = -Fx * sin(beta);
  annotation(experiment(StopTime = 2, Interval = 0.01, Tolerance = 1e-8));
end SliderCrank;
