// vmtc: flatten -m VMT.CNC.CascadeController
// The controller structure: sampled position loop, feedforward holds, velocity PI with limit and
// anti-windup. Checked by hand: e = s_set - s_meas, v_cmd = Kv_SI*e(sampled) + v_set,
// F_ref = limit(Kp_v*(v_cmd - v_meas + x) + m_ff*a_set), der(x) = ev/Ti + (F_ref - yUnlimited)/(Kp_v*Tt).

// Result:
// class VMT.CNC.CascadeController "Axis controller: sampled position P loop, continuous velocity PI loop, velocity and acceleration feedforward, force limit, current setpoint filters and current loop"
//   parameter Real Kv(final quantity = "PositionLoopGain", final unit = "m/(min.mm)") = 1 "position loop gain as in the CNC: (m/min) of speed command per mm of following error";
//   final parameter Real Kv_SI(final quantity = "PositionLoopGain", final unit = "1/s") = Kv * 1000 / 60 "position loop gain in 1/s (1 (m/min)/mm = 16.667 1/s)";
//   parameter Real Ts(final quantity = "Time", final unit = "s", min = 0) = 0.001 "sample period of the position loop";
//   parameter Real velocityFeedforward = 1 "weight of the velocity feedforward (1: full, 0: none)";
//   parameter Real accelerationFeedforward = 1 "weight of the acceleration feedforward (1: full, 0: none)";
//   parameter Real m_ff(final quantity = "Mass", final unit = "kg", min = 0) = 100 "moving mass assumed by the acceleration feedforward";
//   parameter Real Kp_v(final quantity = "TranslationalDampingConstant", final unit = "N.s/m", min = 0) = 10000.0 "proportional gain of the velocity loop (force per speed error)";
//   parameter Real Ti_v(final quantity = "Time", final unit = "s", min = 0) = 0.01 "integral time of the velocity loop";
//   parameter Real F_max(final quantity = "Force", final unit = "N", min = 0) = 5000 "limit of the force command";
//   parameter Boolean useVelocityCorrection = false "input v_correction added to the speed command (gantry cross-coupling)";
//   parameter Boolean useLowPass = false "current setpoint low-pass filter (second order)";
//   parameter Real f_lowPass(final quantity = "Frequency", final unit = "Hz", min = 0) = 1000 "natural frequency of the low-pass filter";
//   parameter Real D_lowPass(final quantity = "DampingRatio", final unit = "1", min = 0) = 0.7 "damping ratio of the low-pass filter";
//   parameter Boolean useNotch = false "current setpoint notch (band-stop) filter";
//   parameter Real f_notch(final quantity = "Frequency", final unit = "Hz", min = 0) = 300 "centre frequency of the notch";
//   parameter Real Dz_notch(final quantity = "DampingRatio", final unit = "1", min = 0) = 0.05 "numerator damping: gain Dz_notch/Dp_notch at f_notch";
//   parameter Real Dp_notch(final quantity = "DampingRatio", final unit = "1", min = 0) = 0.5 "denominator damping: width of the notch";
//   parameter Boolean useCurrentLoop = false "false: ideal, the motor force follows its setpoint at once";
//   parameter Real T_el(final quantity = "Time", final unit = "s", min = 0) = 0.002 "electrical time constant of the motor, L/R";
//   parameter Real Kp_i(min = 0) = 10 "current loop gain: the closed current loop lags by T_el/Kp_i";
//   input Real s_set(unit = "m") "position setpoint";
//   input Real v_set(unit = "m/s") "velocity setpoint (feedforward)";
//   input Real a_set(unit = "m/s2") "acceleration setpoint (feedforward)";
//   input Real s_meas(unit = "m") "measured position (linear scale)";
//   input Real v_meas(unit = "m/s") "measured velocity (motor measuring system)";
//   output Real F_ref(unit = "N") "force command to the motor(s) (with the current loop: the force the motor makes)";
//   output Real e(unit = "m") "following error, s_set - s_meas";
//   Real followingError.y "output signal";
//   Real followingError.u1 "first input signal";
//   Real followingError.u2 "second input signal";
//   Real positionController.y(start = positionController.y_start, fixed = true) "output signal";
//   Real positionController.u "input signal";
//   final parameter Real positionController.Ts(final quantity = "Time", final unit = "s", min = 0) = Ts "sample period";
//   parameter Real positionController.startTime(final quantity = "Time", final unit = "s") = 0 "time of the first sample";
//   parameter Real positionController.y_start = 0 "output before the first sample";
//   final parameter Real positionController.k = Kv_SI "gain";
//   Real velocityCommand.y "output signal";
//   Real velocityCommand.u1 "first input signal";
//   Real velocityCommand.u2 "second input signal";
//   final parameter Real velocityCommand.k1 = 1 "weight of u1";
//   final parameter Real velocityCommand.k2 = velocityFeedforward "weight of u2";
//   Real velocityError.y "output signal";
//   Real velocityError.u1 "first input signal";
//   Real velocityError.u2 "second input signal";
//   Real forceFeedforward.y "output signal";
//   Real forceFeedforward.u "input signal";
//   final parameter Real forceFeedforward.k = accelerationFeedforward * m_ff "gain";
//   Real velocityController.y "output signal";
//   Real velocityController.u "input signal";
//   final parameter Real velocityController.k = Kp_v "proportional gain";
//   final parameter Real velocityController.Ti(final quantity = "Time", final unit = "s", min = 0) = Ti_v "integral time (reset time)";
//   parameter Real velocityController.x_start = 0 "integral state at the start of the simulation";
//   Real velocityController.x "integral state (in units of the input u)";
//   final parameter Real velocityController.yMax = F_max "upper limit of the output";
//   parameter Real velocityController.yMin = -velocityController.yMax "lower limit of the output";
//   parameter Real velocityController.Tt(final quantity = "Time", final unit = "s", min = 0) = 0.9 * velocityController.Ti "tracking time constant of the anti-windup";
//   Real velocityController.u_ff "feedforward signal, added to the controller output before the limit";
//   Real velocityController.yUnlimited "controller output before the limit";
// initial equation
//   velocityController.x = velocityController.x_start;
// equation
//   followingError.y = followingError.u1 - followingError.u2;
//   when sample(positionController.startTime, positionController.Ts) then
//     positionController.y = positionController.k * positionController.u;
//   end when;
//   velocityCommand.y = velocityCommand.k1 * velocityCommand.u1 + velocityCommand.k2 * velocityCommand.u2;
//   velocityError.y = velocityError.u1 - velocityError.u2;
//   forceFeedforward.y = forceFeedforward.k * forceFeedforward.u;
//   assert(velocityController.yMax >= velocityController.yMin, "LimitedPI: yMax must not be smaller than yMin");
//   velocityController.yUnlimited = velocityController.k * (velocityController.u + velocityController.x) + velocityController.u_ff;
//   velocityController.y = if velocityController.yUnlimited > velocityController.yMax then velocityController.yMax elseif velocityController.yUnlimited < velocityController.yMin then velocityController.yMin else velocityController.yUnlimited;
//   der(velocityController.x) = velocityController.u / velocityController.Ti + (velocityController.y - velocityController.yUnlimited) / (velocityController.k * velocityController.Tt);
//   s_set = followingError.u1;
//   s_meas = followingError.u2;
//   followingError.y = e;
//   followingError.y = positionController.u;
//   positionController.y = velocityCommand.u1;
//   v_set = velocityCommand.u2;
//   velocityCommand.y = velocityError.u1;
//   v_meas = velocityError.u2;
//   a_set = forceFeedforward.u;
//   velocityError.y = velocityController.u;
//   forceFeedforward.y = velocityController.u_ff;
//   velocityController.y = F_ref;
// end VMT.CNC.CascadeController;
// exit: 0
// endResult
