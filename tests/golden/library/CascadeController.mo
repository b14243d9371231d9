// vmtc: check -m VMT.CNC.CascadeController
// Hand count (MLS 4.7): unknowns 25: the 7 interface signals, followingError 3, positionController 2,
// velocityCommand 3, velocityError 3, forceFeedforward 2, velocityController 5 (y, u, u_ff, x,
// yUnlimited); the 5 inputs are top-level inputs, so 20 unknowns. Equations: followingError 1, the
// when-equation of positionController 1, velocityCommand 1, velocityError 1, forceFeedforward 1,
// velocityController 3 (yUnlimited, y, der(x)); 12 connection equations (11 sets, the following-error
// set {followingError.y, e, positionController.u} has 3 members) = 20. Balanced.

// Result:
// model VMT.CNC.CascadeController
//   variables:        58 scalars (20 unknowns, 5 top-level inputs, 33 parameters, 0 constants)
//   state candidates: 1
//   equations:        20 (1 initial)
//   balanced:         yes
//   aliases removed:  12
//   index:            1 (0 equations differentiated)
//   states:           1: velocityController.x
//   dummy derivatives: 0: none
//   blocks:           8 (8 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   1 conditions (1 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
