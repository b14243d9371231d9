// vmtc: flatten -m WhenReinit
// when/elsewhen with reinit(): a bouncing ball (MLS 8.3.5, 8.3.6).
model WhenReinit
  parameter Real e = 0.8;
  Real h(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Integer bounces(start = 0);
equation
  der(h) = v;
  der(v) = -9.81;
  when h < 0 then
    reinit(v, -e * pre(v));
    bounces = pre(bounces) + 1;
  elsewhen time > 10 then
    bounces = 0;
  end when;
end WhenReinit;

// Result:
// class WhenReinit
//   parameter Real e = 0.8;
//   Real h(start = 1, fixed = true);
//   Real v(start = 0, fixed = true);
//   Integer bounces(start = 0);
// equation
//   der(h) = v;
//   der(v) = -9.81;
//   when h < 0 then
//     reinit(v, -e * pre(v));
//     bounces = pre(bounces) + 1;
//   elsewhen time > 10 then
//     bounces = 0;
//   end when;
// end WhenReinit;
// exit: 0
// endResult
