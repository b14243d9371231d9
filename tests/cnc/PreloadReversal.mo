// Two motors drive one carriage through torsionally compliant shafts and two pinions on one rack
// (the paper's Gepro X axis, fig. 2 and 4): a speed loop commands the axis torque, which
// VMT.CNC.PreloadTorqueSplit shares between the motors with an electrical preload. The speed
// setpoint reverses: v_set = V sin(2 pi f t).
model PreloadReversal
  import Rotational = VMT.Mechanics.Rotational;
  import Translational = VMT.Mechanics.Translational;
  parameter Real preload = 40 "tension torque [N.m]";
  parameter Real K_balance = 0 "balancing loop gain [N.m.s/rad]";
  parameter Real V = 0.2 "speed amplitude [m/s]";
  parameter Real f = 1 "reversal frequency [Hz]";
  parameter Real r = 0.05 "pitch radius of the pinions [m]";
  parameter Real m = 400 "carriage mass [kg]";
  parameter Real c = 2e4 "torsional stiffness of each drive train [N.m/rad]";
  VMT.CNC.PreloadTorqueSplit split(preload = preload, K_balance = K_balance);
  VMT.Control.PI speedController(k = 200, Ti = 0.05) "axis speed loop, torque per m/s";
  Rotational.Torque drive1;
  Rotational.Torque drive2;
  Rotational.Inertia motor1(J = 5e-3);
  Rotational.Inertia motor2(J = 5e-3);
  Rotational.SpringDamper shaft1(c = c, d = 2);
  Rotational.SpringDamper shaft2(c = c, d = 2);
  Rotational.Inertia pinion1(J = 1e-3);
  Rotational.Inertia pinion2(J = 1e-3);
  VMT.Drives.RackPinion rack1(r = r);
  VMT.Drives.RackPinion rack2(r = r);
  Translational.Mass carriage(m = m);
  Real v_set = V * sin(2 * 3.14159265358979 * f * time) "speed setpoint [m/s]";
  output Real tau1 = split.tau1 "torque of motor 1";
  output Real tau2 = split.tau2 "torque of motor 2";
  output Real tau_ref = speedController.y "axis torque command";
  output Real twist1 = shaft1.phi_rel "twist of drive train 1";
  output Real twist2 = shaft2.phi_rel "twist of drive train 2";
equation
  speedController.u = v_set - carriage.v;
  connect(speedController.y, split.tau_ref);
  split.w1 = motor1.w;
  split.w2 = motor2.w;
  connect(split.tau1, drive1.tau);
  connect(split.tau2, drive2.tau);
  connect(drive1.flange, motor1.flange_a);
  connect(drive2.flange, motor2.flange_a);
  connect(motor1.flange_b, shaft1.flange_a);
  connect(motor2.flange_b, shaft2.flange_a);
  connect(shaft1.flange_b, pinion1.flange_a);
  connect(shaft2.flange_b, pinion2.flange_a);
  connect(pinion1.flange_b, rack1.flangeR);
  connect(pinion2.flange_b, rack2.flangeR);
  connect(rack1.flangeT, carriage.flange_a);
  connect(rack2.flangeT, carriage.flange_b);
end PreloadReversal;
