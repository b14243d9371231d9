// vmtc: check -m BallScrewDrive
// Servo motor -> coupling -> ball screw (with screw inertia) -> table. Hand count (MLS 4.7):
// unknowns: current source y 1; motor u, i, limiter u/y, flange 2, tau, w, rotor (4 flange + phi, w, a),
// airGap (flange 2 + tau) = 1+1+2+2+1+1+7+3 = 18; coupling 4 + phi_rel, tau, w_rel = 7; screwInertia 7;
// ball screw: flangeR 2, flangeT 2, shaftTorsion 7, screw 4, axialCompliance 7 = 22; table 7 = 62.
// Equations: source 1; motor: limiter input, i, tau, airGap.tau binding eq, w, limiter 1, rotor 5,
// airGap 1, connects {airGap.flange, rotor.flange_a} 2, {rotor.flange_b, flange} 2 = 16 (the flange
// flow sum with its outside connector closes at the parent); coupling 5, screwInertia 5; ball screw:
// shaftTorsion 5, screw 2, axialCompliance 5, its three inner connections 2 each, and the two to the
// outside connectors 2 each = 22; table 5; top connections: {source, motor.u} 1, motor/coupling 2,
// coupling/screwInertia/ballScrew.flangeR 3 (2 potential + 1 flow), ballScrew/table 2 = 8; total
// 1 + 16 + 5 + 5 + 22 + 5 + 8 = 62. Balanced.
model BallScrewDrive "Servo motor driving a table through a coupling and a ball screw"
  VMT.Control.Constant current(k = 2);
  VMT.Drives.ServoMotor motor(currentCommand = true, kT = 1.1, tau_max = 15, J_rotor = 1.2e-3);
  VMT.Mechanics.Rotational.SpringDamper coupling(c = 1.5e4, d = 2, phi_rel(fixed = true), w_rel(fixed = true));
  VMT.Mechanics.Rotational.Inertia screwInertia(J = 1.5e-3, phi(fixed = true), w(fixed = true));
  VMT.Drives.BallScrew ballScrew(lead = 0.016, c_torsion = 1.2e4, c_axial = 1.5e8,
    shaftTorsion(phi_rel(fixed = true), w_rel(fixed = true)),
    axialCompliance(s_rel(fixed = true), v_rel(fixed = true)));
  VMT.Mechanics.Translational.Mass table(m = 250);
equation
  connect(current.y, motor.u);
  connect(motor.flange, coupling.flange_a);
  connect(coupling.flange_b, screwInertia.flange_a);
  connect(screwInertia.flange_a, ballScrew.flangeR);
  connect(ballScrew.flangeT, table.flange_a);
end BallScrewDrive;

// Result:
// model BallScrewDrive
//   variables:        95 scalars (62 unknowns, 0 top-level inputs, 33 parameters, 0 constants)
//   state candidates: 9
//   equations:        62 (0 initial)
//   balanced:         yes
// exit: 0
// endResult
