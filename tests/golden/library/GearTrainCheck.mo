// vmtc: check -m VMT.Examples.GearTrain
// Hand count (MLS 4.7): unknowns current 1; motor 18 (u, i, limiter u/y, flange 2, tau, w, rotor 7,
// airGap 3); gearbox 22 (flanges 4, inputInertia 7, gear 4, outputCompliance 7); load 7; bearingFriction
// 7; housing 2; loadSpeed 3 = 60. Equations: current 1; motor 16; gearbox 20 (5 + 2 + 5 + four
// connections of 2); load 5; bearingFriction 5; housing 1; loadSpeed 2; connections: current/motor 1,
// motor/gearbox 2, gearbox/load 2, {load.flange_b, bearingFriction.flange_a, loadSpeed.flange} 3,
// bearingFriction/housing 2 = 60. Balanced.

// Result:
// model VMT.Examples.GearTrain
//   variables:        87 scalars (60 unknowns, 0 top-level inputs, 27 parameters, 0 constants)
//   state candidates: 9
//   equations:        60 (0 initial)
//   balanced:         yes
//   aliases removed:  37
//   index:            2 (5 equations differentiated)
//   states:           4: motor.rotor.phi, gearbox.inputInertia.w, gearbox.outputCompliance.phi_rel, load.w
//   dummy derivatives: 5: der(motor.rotor.w), der(load.phi), der(bearingFriction.phi_rel), der(der(motor.rotor.phi)), der(gearbox.gear.flange_b.phi)
//   blocks:           23 (22 explicit assignments)
//   implicit system:  6 equations, 1 algebraic loops (largest 6), torn to 1 iteration variables
//   initialization:   4 conditions (4 given, 0 states at their start values), solved as a system
// ../../library/VMT/Mechanics/Rotational/PartialCompliant.mo:4:15: warning[S020]: 'bearingFriction.phi_rel' has stateSelect = StateSelect.prefer but was not chosen as a state
//  4 |   Units.Angle phi_rel "relative rotation angle, flange_b.phi - flange_a.phi";
//    |               ^~~~~~~
// help: the constraints leave fewer states than preferred; another variable of its constraint was chosen
// exit: 0
// endResult
