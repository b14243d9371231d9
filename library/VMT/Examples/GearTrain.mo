within VMT.Examples;
model GearTrain "Servo motor with constant current driving a load inertia through a compliant gearbox"
  Drives.ServoMotor motor(currentCommand = true, kT = 1.2, tau_max = 30, J_rotor = 1.5e-3) "servo motor";
  Control.Constant current(k = 5) "current command, 5 A";
  Drives.Gearbox gearbox(ratio = 10, J_reflected = 2e-4, c = 2e4, d = 20,
    outputCompliance(phi_rel(fixed = true), w_rel(fixed = true))) "gearbox 10:1, output shaft initially relaxed";
  Mechanics.Rotational.Inertia load(J = 0.5, phi(start = 0, fixed = true), w(start = 0, fixed = true)) "load inertia on the output shaft";
  Mechanics.Rotational.Damper bearingFriction(d = 2) "viscous friction of the load bearings";
  Mechanics.Rotational.Fixed housing "inertial frame";
  Mechanics.Rotational.SpeedSensor loadSpeed "angular velocity of the load";
equation
  connect(current.y, motor.u);
  connect(motor.flange, gearbox.flange_a);
  connect(gearbox.flange_b, load.flange_a);
  connect(load.flange_b, bearingFriction.flange_a);
  connect(bearingFriction.flange_b, housing.flange);
  connect(load.flange_b, loadSpeed.flange);
  annotation(experiment(StartTime = 0, StopTime = 2, Interval = 1e-3),
    Documentation(info = "<html><p>Motor torque 6 N.m, 60 N.m at the gearbox output; the load accelerates against the bearing friction
towards <code>w = 60/2 = 30 rad/s</code> with the time constant <code>(0.5 + 100*(1.5e-3 + 2e-4))/2 = 0.34 s</code>,
with a superposed torsional vibration of the output shaft. Note that the bearing damper, being connected
between the load and the fixed housing, has <code>w_rel = -w</code>.</p></html>"));
end GearTrain;
