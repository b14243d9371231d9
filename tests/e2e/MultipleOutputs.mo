// Functions with several outputs (MLS 12.4.3): a circle traced by (x, y) = circle(time, R), which
// index reduction differentiates twice for the forces (each output's derivative generated from
// the body), and an output skipped with (, a) = polar(...).
model MultipleOutputs
  function circle
    input Real t;
    input Real R;
    output Real x;
    output Real y;
  algorithm
    x := R * cos(t);
    y := R * sin(t);
  end circle;

  function polar "(r, phi) of (x, y)"
    input Real x;
    input Real y;
    output Real r;
    output Real phi;
  algorithm
    r := sqrt(x ^ 2 + y ^ 2);
    phi := atan2(y, x);
  end polar;

  parameter Real m = 2, R = 0.5;
  Real x, y, vx, vy, fx, fy, r, angle;
equation
  (x, y) = circle(time, R);
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = fx;
  m * der(vy) = fy;
  (r, angle) = polar(x, y);
  annotation(experiment(StopTime = 3, Interval = 0.05, Tolerance = 1e-9));
end MultipleOutputs;
