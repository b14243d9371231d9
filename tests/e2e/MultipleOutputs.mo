// Functions with several outputs (MLS 12.4.3): a circle traced by (x, y) = circle(time, R), which
// index reduction differentiates twice for the forces (each output's derivative generated from
// the body), a skipped output, and a tuple assignment inside a function whose arguments read
// its targets.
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

  function swapped "(b, a) by a tuple assignment that reads what it assigns"
    input Real a;
    input Real b;
    output Real first;
    output Real second;
  algorithm
    first := a;
    second := b;
    (first, second) := polar(second, first);
  end swapped;

  parameter Real m = 2, R = 0.5;
  Real x, y, vx, vy, fx, fy, r, angle, r2, angle2, angle3;
equation
  (x, y) = circle(time, R);
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = fx;
  m * der(vy) = fy;
  (r, angle) = polar(x, y);
  (r2, angle2) = swapped(x, y);
  (, angle3) = polar(1, time);
  annotation(experiment(StopTime = 3, Interval = 0.05, Tolerance = 1e-9));
end MultipleOutputs;
