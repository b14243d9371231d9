// vmtc: flatten -m SampledBlocks
// The sampled blocks on one ramp: a zero-order hold, a sampled P and a sampled PI controller, with
// different periods. Checked by hand: each block is one when-equation on sample(startTime, Ts) with
// its assignments; the PI integrates with pre(x); the outputs have fixed start values.
model SampledBlocks "Sampled blocks driven by a continuous signal"
  VMT.Control.Integrator ramp(k = 1);
  VMT.Control.Constant one(k = 1);
  VMT.Control.Discrete.ZeroOrderHold hold(Ts = 0.01);
  VMT.Control.Discrete.P p(k = 3, Ts = 0.002);
  VMT.Control.Discrete.PI pi(k = 2, Ti = 0.05, Ts = 0.001, startTime = 0.1, y_start = 1);
equation
  connect(one.y, ramp.u);
  connect(ramp.y, hold.u);
  connect(ramp.y, p.u);
  connect(hold.y, pi.u);
end SampledBlocks;

// Result:
// class SampledBlocks "Sampled blocks driven by a continuous signal"
//   Real ramp.y "output signal";
//   Real ramp.u "input signal";
//   parameter Real ramp.k = 1 "integrator gain [1/s]";
//   parameter Real ramp.y_start = 0 "output at the start of the simulation";
//   Real one.y "output signal";
//   parameter Real one.k = 1 "value of the output";
//   Real hold.y(start = hold.y_start, fixed = true) "output signal";
//   Real hold.u "input signal";
//   parameter Real hold.Ts(final quantity = "Time", final unit = "s", min = 0) = 0.01 "sample period";
//   parameter Real hold.startTime(final quantity = "Time", final unit = "s") = 0 "time of the first sample";
//   parameter Real hold.y_start = 0 "output before the first sample";
//   final parameter Real hold.k = 1 "gain";
//   Real p.y(start = p.y_start, fixed = true) "output signal";
//   Real p.u "input signal";
//   parameter Real p.Ts(final quantity = "Time", final unit = "s", min = 0) = 0.002 "sample period";
//   parameter Real p.startTime(final quantity = "Time", final unit = "s") = 0 "time of the first sample";
//   parameter Real p.y_start = 0 "output before the first sample";
//   parameter Real p.k = 3 "gain";
//   Real pi.y(start = pi.y_start, fixed = true) "output signal";
//   Real pi.u "input signal";
//   parameter Real pi.Ts(final quantity = "Time", final unit = "s", min = 0) = 0.001 "sample period";
//   parameter Real pi.startTime(final quantity = "Time", final unit = "s") = 0.1 "time of the first sample";
//   parameter Real pi.y_start = 1 "output before the first sample";
//   parameter Real pi.k = 2 "proportional gain";
//   parameter Real pi.Ti(final quantity = "Time", final unit = "s", min = 0) = 0.05 "integral time (reset time)";
//   discrete Real pi.x(start = 0, fixed = true) "integral state, in units of the input";
// initial equation
//   ramp.y = ramp.y_start;
// equation
//   der(ramp.y) = ramp.k * ramp.u;
//   one.y = one.k;
//   when sample(hold.startTime, hold.Ts) then
//     hold.y = hold.k * hold.u;
//   end when;
//   when sample(p.startTime, p.Ts) then
//     p.y = p.k * p.u;
//   end when;
//   when sample(pi.startTime, pi.Ts) then
//     pi.x = pre(pi.x) + pi.Ts / pi.Ti * pi.u;
//     pi.y = pi.k * (pi.u + pi.x);
//   end when;
//   one.y = ramp.u;
//   ramp.y = hold.u;
//   ramp.y = p.u;
//   hold.y = pi.u;
// end SampledBlocks;
// exit: 0
// endResult
