within VMT.CNC;
block CascadeController "Axis controller: sampled position P loop, continuous velocity PI loop, velocity and acceleration feedforward, force limit, current setpoint filters and current loop"
  parameter Units.PositionLoopGainCNC Kv = 1 "position loop gain as in the CNC: (m/min) of speed command per mm of following error";
  final parameter Units.PositionLoopGain Kv_SI = Kv*1000/60 "position loop gain in 1/s (1 (m/min)/mm = 16.667 1/s)";
  parameter Units.Time Ts(min = 0) = 1e-3 "sample period of the position loop";
  parameter Real velocityFeedforward = 1 "weight of the velocity feedforward (1: full, 0: none)";
  parameter Real accelerationFeedforward = 1 "weight of the acceleration feedforward (1: full, 0: none)";
  parameter Units.Mass m_ff(min = 0) = 100 "moving mass assumed by the acceleration feedforward";
  parameter Units.TranslationalDampingConstant Kp_v(min = 0) = 1e4 "proportional gain of the velocity loop (force per speed error)";
  parameter Units.Time Ti_v(min = 0) = 0.01 "integral time of the velocity loop";
  parameter Units.Force F_max(min = 0) = 5000 "limit of the force command";
  parameter Boolean useVelocityCorrection = false "input v_correction added to the speed command (gantry cross-coupling)" annotation(Evaluate = true);
  parameter Boolean useLowPass = false "current setpoint low-pass filter (second order)" annotation(Evaluate = true);
  parameter Units.Frequency f_lowPass(min = 0) = 1000 "natural frequency of the low-pass filter";
  parameter Units.DampingRatio D_lowPass = 0.7 "damping ratio of the low-pass filter";
  parameter Boolean useNotch = false "current setpoint notch (band-stop) filter" annotation(Evaluate = true);
  parameter Units.Frequency f_notch(min = 0) = 300 "centre frequency of the notch";
  parameter Units.DampingRatio Dz_notch = 0.05 "numerator damping: gain Dz_notch/Dp_notch at f_notch";
  parameter Units.DampingRatio Dp_notch = 0.5 "denominator damping: width of the notch";
  parameter Boolean useCurrentLoop = false "false: ideal, the motor force follows its setpoint at once" annotation(Evaluate = true);
  parameter Units.Time T_el(min = 0) = 2e-3 "electrical time constant of the motor, L/R";
  parameter Real Kp_i(min = 0) = 10 "current loop gain: the closed current loop lags by T_el/Kp_i";
  Control.RealInput s_set(unit = "m") "position setpoint";
  Control.RealInput v_set(unit = "m/s") "velocity setpoint (feedforward)";
  Control.RealInput a_set(unit = "m/s2") "acceleration setpoint (feedforward)";
  Control.RealInput s_meas(unit = "m") "measured position (linear scale)";
  Control.RealInput v_meas(unit = "m/s") "measured velocity (motor measuring system)";
  Control.RealInput v_correction(unit = "m/s") if useVelocityCorrection "added to the speed command (e.g. the gantry's synchronization)";
  Control.RealOutput F_ref(unit = "N") "force command to the motor(s) (with the current loop: the force the motor makes)";
  Control.RealOutput e(unit = "m") "following error, s_set - s_meas";
  Control.Feedback followingError "following error s_set - s_meas";
  Control.Discrete.P positionController(final k = Kv_SI, final Ts = Ts) "position loop, sampled";
  Control.Add velocityCommand(final k1 = 1, final k2 = velocityFeedforward) "speed command: position loop output plus velocity feedforward";
  Control.Add correctedCommand if useVelocityCorrection "speed command plus the correction";
  Control.Feedback velocityError "speed error";
  Control.Gain forceFeedforward(final k = accelerationFeedforward*m_ff) "acceleration feedforward force m_ff*a_set";
  Control.LimitedPI velocityController(final k = Kp_v, final Ti = Ti_v, final yMax = F_max) "velocity loop with force limit and anti-windup";
  Control.PT2 lowPass(final f0 = f_lowPass, final D = D_lowPass) if useLowPass "current setpoint low-pass filter";
  Control.Notch notch(final f0 = f_notch, final Dz = Dz_notch, final Dp = Dp_notch) if useNotch "current setpoint notch filter";
  CurrentLoop currentLoop(final T_el = T_el, final Kp = Kp_i) if useCurrentLoop "current loop on the motor's electrical lag";
equation
  connect(s_set, followingError.u1);
  connect(s_meas, followingError.u2);
  connect(followingError.y, e);
  connect(followingError.y, positionController.u);
  connect(positionController.y, velocityCommand.u1);
  connect(v_set, velocityCommand.u2);
  if useVelocityCorrection then
    connect(velocityCommand.y, correctedCommand.u1);
    connect(v_correction, correctedCommand.u2);
    connect(correctedCommand.y, velocityError.u1);
  else
    connect(velocityCommand.y, velocityError.u1);
  end if;
  connect(v_meas, velocityError.u2);
  connect(a_set, forceFeedforward.u);
  connect(velocityError.y, velocityController.u);
  connect(forceFeedforward.y, velocityController.u_ff);
  // Force (current) setpoint -> [low-pass] -> [notch] -> [current loop] -> F_ref.
  if useLowPass then
    connect(velocityController.y, lowPass.u);
  end if;
  if useNotch then
    if useLowPass then
      connect(lowPass.y, notch.u);
    else
      connect(velocityController.y, notch.u);
    end if;
  end if;
  if useCurrentLoop then
    if useNotch then
      connect(notch.y, currentLoop.u);
    elseif useLowPass then
      connect(lowPass.y, currentLoop.u);
    else
      connect(velocityController.y, currentLoop.u);
    end if;
  end if;
  if useCurrentLoop then
    connect(currentLoop.y, F_ref);
  elseif useNotch then
    connect(notch.y, F_ref);
  elseif useLowPass then
    connect(lowPass.y, F_ref);
  else
    connect(velocityController.y, F_ref);
  end if;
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
paper (fig. 3). The force (current) setpoint passes, when switched on, a second-order low-pass
(<code>Control.PT2</code>), a notch (<code>Control.Notch</code>, the band-stop current setpoint filter of
the 840D) and the current loop (<code>CurrentLoop</code>: PI on the winding's lag <code>T_el</code>,
closed loop <code>1/(1 + s*T_el/Kp_i)</code>); switched off they are ideal, as in the paper's
simplified transient model.</p>
</html>"));
end CascadeController;
