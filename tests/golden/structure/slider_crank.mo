// vmtc: check -m SliderCrank
// A crank (angle phi, inertia J) driving a massless rod of length l to a slider of mass m on the
// x axis. Reference: one degree of freedom (the crank), so 2 states; the two loop-closure
// constraints (x and y of the rod end) are position-level, so index 3. stateSelect = prefer on the
// crank angle and speed must make exactly those the states.
model SliderCrank
  parameter Real r = 0.1, l = 0.3, m = 1, J = 0.01, T = 1;
  Real phi(start = 0.1, stateSelect = StateSelect.prefer), w(stateSelect = StateSelect.prefer);
  Real xs, vs, beta, Fx, Fy;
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
end SliderCrank;

// Result:
// model SliderCrank
//   variables:        12 scalars (7 unknowns, 0 top-level inputs, 5 parameters, 0 constants)
//   state candidates: 4
//   equations:        7 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            3 (6 equations differentiated)
//   states:           2: phi, w
//   dummy derivatives: 6: der(xs), der(vs), der(beta), der(der(phi)), der(der(beta)), der(der(xs))
//   blocks:           7 (5 explicit assignments)
//   implicit system:  8 equations, 1 algebraic loops (largest 7), torn to 2 iteration variables
//   initialization:   2 conditions (0 given, 2 states at their start values), start values of the states
// exit: 0
// endResult
