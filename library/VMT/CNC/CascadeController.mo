within VMT.CNC;
block CascadeController "Axis controller: sampled position P loop, continuous velocity PI loop, velocity and acceleration feedforward, force limit"
  parameter Units.PositionLoopGainCNC Kv = 1 "position loop gain as in the CNC: (m/min) of speed command per mm of following error";
  final parameter Units.PositionLoopGain Kv_SI = Kv*1000/60 "position loop gain in 1/s (1 (m/min)/mm = 16.667 1/s)";
  parameter Units.Time Ts(min = 0) = 1e-3 "sample period of the position loop";
  parameter Real velocityFeedforward = 1 "weight of the velocity feedforward (1: full, 0: none)";
  parameter Real accelerationFeedforward = 1 "weight of the acceleration feedforward (1: full, 0: none)";
  parameter Units.Mass m_ff(min = 0) = 100 "moving mass assumed by the acceleration feedforward";
  parameter Units.TranslationalDampingConstant Kp_v(min = 0) = 1e4 "proportional gain of the velocity loop (force per speed error)";
  parameter Units.Time Ti_v(min = 0) = 0.01 "integral time of the velocity loop";
  parameter Units.Force F_max(min = 0) = 5000 "limit of the force command";
  Control.RealInput s_set(unit = "m") "position setpoint";
  Control.RealInput v_set(unit = "m/s") "velocity setpoint (feedforward)";
  Control.RealInput a_set(unit = "m/s2") "acceleration setpoint (feedforward)";
  Control.RealInput s_meas(unit = "m") "measured position (linear scale)";
  Control.RealInput v_meas(unit = "m/s") "measured velocity (motor measuring system)";
  Control.RealOutput F_ref(unit = "N") "force command to the motor(s)";
  Control.RealOutput e(unit = "m") "following error, s_set - s_meas";
  Control.Feedback followingError "following error s_set - s_meas";
  Control.Discrete.P positionController(final k = Kv_SI, final Ts = Ts) "position loop, sampled";
  Control.Add velocityCommand(final k1 = 1, final k2 = velocityFeedforward) "speed command: position loop output plus velocity feedforward";
  Control.Feedback velocityError "speed error";
  Control.Gain forceFeedforward(final k = accelerationFeedforward*m_ff) "acceleration feedforward force m_ff*a_set";
  Control.LimitedPI velocityController(final k = Kp_v, final Ti = Ti_v, final yMax = F_max) "velocity loop with force limit and anti-windup";
equation
  connect(s_set, followingError.u1);
  connect(s_meas, followingError.u2);
  connect(followingError.y, e);
  connect(followingError.y, positionController.u);
  connect(positionController.y, velocityCommand.u1);
  connect(v_set, velocityCommand.u2);
  connect(velocityCommand.y, velocityError.u1);
  connect(v_meas, velocityError.u2);
  connect(a_set, forceFeedforward.u);
  connect(velocityError.y, velocityController.u);
  connect(forceFeedforward.y, velocityController.u_ff);
  connect(velocityController.y, F_ref);
  annotation(Documentation(info = "<html>
<p>Position loop, sampled every <code>Ts</code>: <code>Kv_SI*e</code> with <code>e = s_set - s_meas</code>,
held between samples. Speed command <code>v_cmd = Kv_SI*e + velocityFeedforward*v_set</code>. The velocity
loop and the feedforward paths are continuous: the drive closes the speed loop every 125-250 us and
interpolates the feedforward finely (Siemens 840D), far faster than the position cycle. A feedforward
held over the whole position cycle would lag by <code>Ts/2</code> and leave a following error of about
<code>a*Ts/(2*Kv_SI)</code> (0.1 mm at 10 m/s2, Ts = 1 ms, Kv_SI = 50 1/s). Velocity loop: <code>F_ref = limit(Kp_v*(ev + x) + accelerationFeedforward*m_ff*a_set)</code>,
<code>ev = v_cmd - v_meas</code>, <code>der(x) = ev/Ti_v</code> plus back-calculation anti-windup
(<code>Control.LimitedPI</code>). Without feedforward the following error at constant speed is
<code>v/Kv_SI</code> (1 mm at 1 m/min for Kv = 1 (m/min)/mm); with full velocity feedforward it is
ideally zero. The structure follows the Fagor 8070 and Siemens 840D controller models of the VMT
paper (fig. 3) without the current loop and filters.</p>
</html>"));
end CascadeController;
