// vmtc: check -m FastAxisMove -L ../../examples/FastAxisMove
// The flagship example, checked for balance (MLS 4.7). Hand count: unknowns: 8 top-level outputs;
// setpoint 8 (s, v, a, tau, tau3, aHalf, vHalf, sHalf); controller 25 (see CascadeController.mo; its
// inputs are not top-level here); forceSplit 2; motor1, motor2 9 each (u, i, limiter u/y, two flanges,
// F); bed 2; carriage, slideCompliance, table, guideFriction 7 each; scale 5; motorSpeed 3 = 99.
// Equations: outputs 8; setpoint 8; controller 8 + 12 internal connections; forceSplit 1; motors 6
// each; bed 1; the four two-flange elements 5 each; scale 3; motorSpeed 2 = 75; connections: signals
// 6 sets of 2 and {forceSplit.y, motor1.u, motor2.u} = 8; bed flange set of 5 members 4 + 1, carriage
// flange_a set of 4 members 3 + 1, carriage flange_b set of 3 members 2 + 1, slideCompliance/table 2,
// table/scale 2 = 16; total 99. Balanced.

// Result:
// model FastAxisMove
//   variables:        195 scalars (99 unknowns, 0 top-level inputs, 96 parameters, 0 constants)
//   state candidates: 8
//   equations:        99 (1 initial)
//   balanced:         yes
//   aliases removed:  57
//   index:            2 (2 equations differentiated)
//   states:           5: controller.velocityController.x, carriage.v, slideCompliance.s_rel, table.v, guideFriction.s_rel
//   dummy derivatives: 2: der(carriage.s), der(table.s)
//   blocks:           44 (44 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   5 conditions (5 given, 0 states at their start values), solved as a system
// ../../library/VMT/Mechanics/Translational/PartialRigid.mo:4:18: warning[S020]: 'carriage.s' has stateSelect = StateSelect.prefer but was not chosen as a state
//  4 |   Units.Position s "absolute position of the component";
//    |                  ^
// help: the constraints leave fewer states than preferred; another variable of its constraint was chosen
// exit: 0
// endResult
