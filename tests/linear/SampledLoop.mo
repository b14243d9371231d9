// A mass under a continuous velocity loop (gain Kp on the velocity error) whose speed command is
// a position P loop sampled every Ts (Kv), driven by the top-level input s_set.
model SampledLoop
  parameter Real m = 10 "mass [kg]";
  parameter Real Kp = 400 "velocity loop gain [N.s/m]";
  parameter Real Kv = 20 "position loop gain [1/s]";
  parameter Real Ts = 1e-3 "sampling period [s]";
  input Real s_set "position setpoint [m]";
  Real x(start = 0, fixed = true) "position [m]";
  Real v(start = 0, fixed = true) "velocity [m/s]";
  discrete Real v_cmd(start = 0) "speed command [m/s]";
  discrete Integer samples(start = 0) "position loop cycles so far";
equation
  when sample(0, Ts) then
    v_cmd = Kv * (s_set - x);
    samples = pre(samples) + 1;
  end when;
  der(x) = v;
  m * der(v) = Kp * (v_cmd - v);
end SampledLoop;
