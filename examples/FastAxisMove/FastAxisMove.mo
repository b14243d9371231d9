// The flagship example: the quickest 100 mm move of the Y axis of a box-in-box machine driven by two
// linear motors (VMT paper, validation test 5.1.2, figures 9 and 10), written with the VMT library.
// Checked, simulated and plotted by scripts/run-example:
//   build/bin/vmtc simulate examples/FastAxisMove/FastAxisMove.mo -m FastAxisMove
model FastAxisMove "Fast 100 mm axis move: S-curve setpoint, cascade CNC controller with feedforward, two linear motors, compliant two-mass slide, linear scale"
  import VMT.Units;
  import Translational = VMT.Mechanics.Translational;

  // Move: the quickest 100 mm move of the validation test of the VMT paper (Twin-Control, sect. 5.1.2).
  // Limits of the order of high-speed linear-motor axes (60 m/min, about 1 g; Altintas et al., "Machine
  // tool feed drives", CIRP Annals 60(2), 2011). At these limits 100 mm is too short to cruise at V,
  // so the generator lowers the peak velocity to about 0.78 m/s.
  parameter Units.Length L = 0.1 "length of the move";
  parameter Units.Velocity V = 1 "velocity limit (60 m/min)";
  parameter Units.Acceleration A = 10 "acceleration limit";
  parameter Units.Jerk J = 200 "jerk limit";

  // Slide: a carriage carrying the motor primaries and a table with the scale reading head, coupled by
  // the compliance of the slide structure. First axial mode sqrt(c*(m1 + m2)/(m1*m2))/(2*pi) = 103 Hz,
  // the order of the lowest peaks (about 110 Hz) in the measured FRF of the VMT paper (sect. 5.1.1);
  // damping ratio d/(2*sqrt(c*m1*m2/(m1 + m2))) = 0.05, a few percent as usual for bolted structures.
  parameter Units.Mass m_carriage = 80 "carriage with the motor primaries";
  parameter Units.Mass m_table = 120 "table, workpiece and scale reading head";
  parameter Units.TranslationalSpringConstant c_slide = 2e7 "axial stiffness between the motor and the measured point";
  parameter Units.TranslationalDampingConstant d_slide = 3000 "axial damping between the motor and the measured point";
  parameter Units.TranslationalDampingConstant d_guide = 300 "viscous friction of the linear guides";

  // Motors: two linear motors in parallel on one slide, as the Y axis of the Comau machine in the VMT
  // paper (sect. 2.2, 5.1.2); force constant and peak force assumed, of the order of mid-size iron-core
  // linear motors (no datasheet values at hand).
  parameter Units.ForceConstant kF = 120 "force constant of each motor";
  parameter Units.Force F_motor_max = 3000 "peak force of each motor";

  // Controller: position cycle 1 ms, as the Siemens 840D (FACTS: position loop about 1 ms); Kv in the
  // CNC unit (m/min)/mm (Fagor: Kv = 1 suits most machines; Heidenhain accepts 0.1..20); the velocity
  // loop closes at about Kp_v/(m1 + m2) = 250 rad/s (40 Hz), well below the 103 Hz mode.
  parameter Units.PositionLoopGainCNC Kv = 3 "position loop gain (50 1/s)";
  parameter Units.Time Ts = 1e-3 "position loop cycle";
  parameter Units.TranslationalDampingConstant Kp_v = 5e4 "velocity loop gain";
  parameter Units.Time Ti_v = 0.01 "velocity loop integral time";

  VMT.CNC.SCurveSetpoint setpoint(L = L, V = V, A = A, J = J, startTime = 0.01) "interpolator: jerk-limited move";
  VMT.CNC.CascadeController controller(Kv = Kv, Ts = Ts, Kp_v = Kp_v, Ti_v = Ti_v,
    m_ff = m_carriage + m_table, F_max = 2*F_motor_max) "axis controller";
  VMT.Control.Gain forceSplit(k = 0.5) "equal share of the force command for each motor";
  VMT.Drives.LinearMotor motor1(kF = kF, F_max = F_motor_max) "first linear motor";
  VMT.Drives.LinearMotor motor2(kF = kF, F_max = F_motor_max) "second linear motor";
  Translational.Fixed bed "machine bed (inertial frame): magnet tracks, guide rails, scale body";
  Translational.Mass carriage(m = m_carriage, stateSelect = StateSelect.prefer,
    s(start = 0, fixed = true), v(start = 0, fixed = true)) "carriage with the motor primaries";
  Translational.SpringDamper slideCompliance(c = c_slide, d = d_slide,
    s_rel(fixed = true), v_rel(fixed = true)) "compliance between the motor and the measured point";
  Translational.Mass table(m = m_table) "table at the measured point";
  Translational.Damper guideFriction(d = d_guide) "viscous guide friction of the carriage";
  VMT.CNC.LinearScale scale "linear scale: position of the table relative to the bed";
  Translational.SpeedSensor motorSpeed "velocity of the carriage (motor measuring system)";

  output Units.Position positionSetpoint "position setpoint of the interpolator";
  output Units.Position positionActual "position measured by the linear scale";
  output Units.Length followingError "following error, setpoint minus measured position";
  output Units.Velocity velocitySetpoint "velocity setpoint of the interpolator";
  output Units.Velocity velocityActual "velocity of the table at the measured point (along the scale)";
  output Units.Force motorForce1 "force of the first linear motor on the carriage";
  output Units.Force motorForce2 "force of the second linear motor on the carriage";
  output Units.Force motorForce "total force of the two motors on the carriage";
equation
  connect(setpoint.s, controller.s_set);
  connect(setpoint.v, controller.v_set);
  connect(setpoint.a, controller.a_set);
  connect(scale.s, controller.s_meas);
  connect(motorSpeed.v, controller.v_meas);
  connect(controller.F_ref, forceSplit.u);
  connect(forceSplit.y, motor1.u);
  connect(forceSplit.y, motor2.u);
  connect(motor1.secondary, bed.flange);
  connect(motor2.secondary, bed.flange);
  connect(motor1.primary, carriage.flange_a);
  connect(motor2.primary, carriage.flange_a);
  connect(bed.flange, guideFriction.flange_a);
  connect(guideFriction.flange_b, carriage.flange_a);
  connect(carriage.flange_b, slideCompliance.flange_a);
  connect(slideCompliance.flange_b, table.flange_a);
  connect(bed.flange, scale.scale);
  connect(table.flange_b, scale.head);
  connect(carriage.flange_b, motorSpeed.flange);
  positionSetpoint = setpoint.s;
  positionActual = scale.s;
  followingError = controller.e;
  velocitySetpoint = setpoint.v;
  velocityActual = table.v;
  motorForce1 = motor1.F;
  motorForce2 = motor2.F;
  motorForce = motor1.F + motor2.F;
  annotation(experiment(StartTime = 0, StopTime = 0.4, Interval = 1e-4),
    Documentation(info = "<html><p>See docs/library.md, section FastAxisMove, for the parameters and their sources.</p></html>"));
end FastAxisMove;
