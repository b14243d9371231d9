// vmtc: check -m VMT.Examples.SpringMass
// Hand count (MLS 4.7): unknowns ground.flange 2; suspension flanges 4, s_rel, f, v_rel; body flanges 4,
// s, v, a; positionSensor flange 2, s = 2 + 7 + 7 + 3 = 19. Equations: ground 1, suspension 5, body 5,
// sensor 2, three connections of two flanges 2 each = 19. Balanced.

// Result:
// model VMT.Examples.SpringMass
//   variables:        26 scalars (19 unknowns, 0 top-level inputs, 7 parameters, 0 constants)
//   state candidates: 3
//   equations:        19 (0 initial)
//   balanced:         yes
//   aliases removed:  12
//   index:            2 (1 equations differentiated)
//   states:           2: suspension.s_rel, body.v
//   dummy derivatives: 1: der(body.s)
//   blocks:           8 (8 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   2 conditions (2 given, 0 states at their start values), solved as a system
// exit: 0
// endResult
