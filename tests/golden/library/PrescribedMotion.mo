// vmtc: check -m PrescribedMotion
// An S-curve moves a mass through the Position source; sensors read the mass. Hand count (MLS 4.7):
// unknowns: setpoint s, v, a, tau, tau3, aHalf, vHalf, sHalf (8); source flange s, f and input s_ref (3);
// mass flanges 4, s, v, a (7); position sensor flange 2 + s (3); speed sensor 2 + v (3) = 24.
// Equations: setpoint 8; source 1; mass 5; sensors 2 + 2; connections: {setpoint.s, source.s_ref} 1,
// {source.flange, mass.flange_a} 2, {mass.flange_b, positionSensor.flange, speedSensor.flange} 2 + 1
// = 24. Balanced. The model has index 3 (the mass position is prescribed); only the count is checked.
model PrescribedMotion "Mass moved along an S-curve by a prescribed position"
  VMT.CNC.SCurveSetpoint setpoint(L = 0.05, V = 0.2, A = 2, J = 40);
  VMT.Mechanics.Translational.Position source;
  VMT.Mechanics.Translational.Mass mass(m = 5);
  VMT.Mechanics.Translational.PositionSensor positionSensor;
  VMT.Mechanics.Translational.SpeedSensor speedSensor;
equation
  connect(setpoint.s, source.s_ref);
  connect(source.flange, mass.flange_a);
  connect(mass.flange_b, positionSensor.flange);
  connect(mass.flange_b, speedSensor.flange);
end PrescribedMotion;

// Result:
// model PrescribedMotion
//   variables:        47 scalars (24 unknowns, 0 top-level inputs, 23 parameters, 0 constants)
//   state candidates: 3
//   equations:        24 (0 initial)
//   balanced:         yes
//   aliases removed:  9
//   index:            3 (9 equations differentiated)
//   states:           0: none
//   dummy derivatives: 9: der(mass.s), der(mass.v), der(setpoint.sHalf), der(setpoint.tau), der(setpoint.tau3), der(der(mass.s)), der(der(setpoint.sHalf)), der(der(setpoint.tau)), der(der(setpoint.tau3))
//   blocks:           24 (24 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
