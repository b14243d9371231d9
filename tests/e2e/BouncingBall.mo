// A ball dropped from h0 onto a rigid floor, losing speed at each impact (coefficient e):
// a state event (h < 0) with reinit of the velocity, and a discrete impact counter.
model BouncingBall
  parameter Real g = 9.81 "gravity [m/s2]";
  parameter Real e = 0.8 "coefficient of restitution";
  parameter Real h0 = 1 "drop height [m]";
  Real h(start = h0, fixed = true) "height [m]";
  Real v(start = 0, fixed = true) "velocity [m/s]";
  Integer impacts(start = 0);
equation
  der(h) = v;
  der(v) = -g;
  when h < 0 then
    reinit(v, -e * pre(v));
    impacts = pre(impacts) + 1;
  end when;
  annotation(experiment(StopTime = 3, Interval = 0.01, Tolerance = 1e-8));
end BouncingBall;
