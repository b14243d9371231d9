within VMT.Examples;
model PISpeedLoop "Speed control of a servo motor and load with a limited PI controller"
  Control.Step speedSetpoint(height = 100, startTime = 0.01) "speed setpoint step to 100 rad/s";
  Control.Feedback speedError "speed error";
  Control.Constant noFeedforward(k = 0) "no torque feedforward";
  Control.LimitedPI speedController(k = 0.5, Ti = 0.02, yMax = 20) "speed PI controller, torque limit 20 N.m";
  Drives.ServoMotor motor(kT = 1, tau_max = 25, J_rotor = 2e-3) "servo motor with torque command";
  Mechanics.Rotational.SpringDamper coupling(c = 5e3, d = 2, phi_rel(fixed = true), w_rel(fixed = true)) "flexible coupling, initially relaxed";
  Mechanics.Rotational.Inertia load(J = 8e-3, phi(start = 0, fixed = true), w(start = 0, fixed = true)) "load inertia";
  Mechanics.Rotational.SpeedSensor motorSpeed "motor speed (encoder)";
equation
  connect(speedSetpoint.y, speedError.u1);
  connect(motorSpeed.w, speedError.u2);
  connect(speedError.y, speedController.u);
  connect(noFeedforward.y, speedController.u_ff);
  connect(speedController.y, motor.u);
  connect(motor.flange, coupling.flange_a);
  connect(coupling.flange_b, load.flange_a);
  connect(motor.flange, motorSpeed.flange);
  annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4),
    Documentation(info = "<html><p>The step of 100 rad/s drives the controller into its 20 N.m limit: the total inertia of 0.01 kg.m2
accelerates at 2000 rad/s2 for about 50 ms, then the anti-windup lets the PI controller leave the limit without
a large overshoot. The load flange_b stays free (zero cut torque).</p></html>"));
end PISpeedLoop;
