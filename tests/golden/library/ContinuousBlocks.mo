// vmtc: flatten -m ContinuousBlocks
// A chain of the continuous blocks: step -> PT1 -> PT2 -> notch -> limiter -> gain, an integrator, a
// PI controller on a feedback and a weighted sum. Checked by hand against the block equations
// (docs/library.md): every connection of signals is one equation, output = input.
model ContinuousBlocks "Continuous signal blocks in series"
  VMT.Control.Step step(height = 2, offset = 1, startTime = 0.5);
  VMT.Control.PT1 pt1(k = 2, T = 0.1);
  VMT.Control.PT2 pt2(f0 = 10, D = 0.7);
  VMT.Control.Notch notch(f0 = 50, Dz = 0.05, Dp = 0.5);
  VMT.Control.Limiter limiter(uMax = 3);
  VMT.Control.Gain gain(k = -1);
  VMT.Control.Integrator integrator(k = 0.5);
  VMT.Control.Feedback feedback;
  VMT.Control.PI pi(k = 2, Ti = 0.2);
  VMT.Control.Add sum(k1 = 1, k2 = -0.5);
equation
  connect(step.y, pt1.u);
  connect(pt1.y, pt2.u);
  connect(pt2.y, notch.u);
  connect(notch.y, limiter.u);
  connect(limiter.y, gain.u);
  connect(gain.y, integrator.u);
  connect(step.y, feedback.u1);
  connect(integrator.y, feedback.u2);
  connect(feedback.y, pi.u);
  connect(pi.y, sum.u1);
  connect(limiter.y, sum.u2);
end ContinuousBlocks;

// Result:
// class ContinuousBlocks "Continuous signal blocks in series"
//   Real step.y "output signal";
//   parameter Real step.height = 2 "height of the step";
//   parameter Real step.offset = 1 "output before the step";
//   parameter Real step.startTime(final quantity = "Time", final unit = "s") = 0.5 "time of the step";
//   Real pt1.y "output signal";
//   Real pt1.u "input signal";
//   parameter Real pt1.k = 2 "static gain";
//   parameter Real pt1.T(final quantity = "Time", final unit = "s", min = 0) = 0.1 "time constant";
//   parameter Real pt1.y_start = 0 "output at the start of the simulation";
//   Real pt2.y "output signal";
//   Real pt2.u "input signal";
//   parameter Real pt2.k = 1 "static gain";
//   parameter Real pt2.f0(final quantity = "Frequency", final unit = "Hz", min = 0) = 10 "natural frequency";
//   parameter Real pt2.D(final quantity = "DampingRatio", final unit = "1", min = 0) = 0.7 "damping ratio";
//   parameter Real pt2.y_start = 0 "output at the start of the simulation";
//   parameter Real pt2.yd_start = 0 "derivative of the output at the start of the simulation";
//   final parameter Real pt2.w0(final quantity = "AngularFrequency", final unit = "rad/s") = 2 * 3.141592653589793 * pt2.f0 "natural angular frequency";
//   Real pt2.yd "derivative of the output";
//   Real notch.y "output signal";
//   Real notch.u "input signal";
//   parameter Real notch.f0(final quantity = "Frequency", final unit = "Hz", min = 0) = 50 "notch (centre) frequency";
//   parameter Real notch.Dz(final quantity = "DampingRatio", final unit = "1", min = 0) = 0.05 "damping ratio of the numerator: depth, gain at f0 is Dz/Dp";
//   parameter Real notch.Dp(final quantity = "DampingRatio", final unit = "1", min = 0) = 0.5 "damping ratio of the denominator: width of the notch";
//   final parameter Real notch.w0(final quantity = "AngularFrequency", final unit = "rad/s") = 2 * 3.141592653589793 * notch.f0 "centre angular frequency";
//   Real notch.x1 "first filter state";
//   Real notch.x2 "second filter state (derivative of x1)";
//   Real limiter.y "output signal";
//   Real limiter.u "input signal";
//   parameter Real limiter.uMax = 3 "upper limit";
//   parameter Real limiter.uMin = -limiter.uMax "lower limit";
//   Real gain.y "output signal";
//   Real gain.u "input signal";
//   parameter Real gain.k = -1 "gain";
//   Real integrator.y "output signal";
//   Real integrator.u "input signal";
//   parameter Real integrator.k = 0.5 "integrator gain [1/s]";
//   parameter Real integrator.y_start = 0 "output at the start of the simulation";
//   Real feedback.y "output signal";
//   Real feedback.u1 "first input signal";
//   Real feedback.u2 "second input signal";
//   Real pi.y "output signal";
//   Real pi.u "input signal";
//   parameter Real pi.k = 2 "proportional gain";
//   parameter Real pi.Ti(final quantity = "Time", final unit = "s", min = 0) = 0.2 "integral time (reset time)";
//   parameter Real pi.x_start = 0 "integral state at the start of the simulation";
//   Real pi.x "integral state (in units of the input u)";
//   Real sum.y "output signal";
//   Real sum.u1 "first input signal";
//   Real sum.u2 "second input signal";
//   parameter Real sum.k1 = 1 "weight of u1";
//   parameter Real sum.k2 = -0.5 "weight of u2";
// initial equation
//   pt1.y = pt1.y_start;
//   pt2.y = pt2.y_start;
//   pt2.yd = pt2.yd_start;
//   notch.x1 = 0;
//   notch.x2 = 0;
//   integrator.y = integrator.y_start;
//   pi.x = pi.x_start;
// equation
//   step.y = step.offset + (if time < step.startTime then 0 else step.height);
//   pt1.T * der(pt1.y) + pt1.y = pt1.k * pt1.u;
//   der(pt2.y) = pt2.yd;
//   der(pt2.yd) = pt2.w0 ^ 2 * (pt2.k * pt2.u - pt2.y) - 2 * pt2.D * pt2.w0 * pt2.yd;
//   der(notch.x1) = notch.x2;
//   der(notch.x2) = notch.u - notch.w0 ^ 2 * notch.x1 - 2 * notch.Dp * notch.w0 * notch.x2;
//   notch.y = notch.u + 2 * (notch.Dz - notch.Dp) * notch.w0 * notch.x2;
//   assert(limiter.uMax >= limiter.uMin, "Limiter: uMax must not be smaller than uMin");
//   limiter.y = if limiter.u > limiter.uMax then limiter.uMax elseif limiter.u < limiter.uMin then limiter.uMin else limiter.u;
//   gain.y = gain.k * gain.u;
//   der(integrator.y) = integrator.k * integrator.u;
//   feedback.y = feedback.u1 - feedback.u2;
//   der(pi.x) = pi.u / pi.Ti;
//   pi.y = pi.k * (pi.u + pi.x);
//   sum.y = sum.k1 * sum.u1 + sum.k2 * sum.u2;
//   step.y = pt1.u;
//   step.y = feedback.u1;
//   pt1.y = pt2.u;
//   pt2.y = notch.u;
//   notch.y = limiter.u;
//   limiter.y = gain.u;
//   limiter.y = sum.u2;
//   gain.y = integrator.u;
//   integrator.y = feedback.u2;
//   feedback.y = pi.u;
//   pi.y = sum.u1;
// end ContinuousBlocks;
// exit: 0
// endResult
