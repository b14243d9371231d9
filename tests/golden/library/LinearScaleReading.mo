// vmtc: flatten -m LinearScaleReading
// A scale between two masses on a spring: the reading is head.s - scale.s + offset and the scale
// adds no force (scale.f = 0 and head.f = 0 appear in the flow sums of both masses' flanges).
model LinearScaleReading "Linear scale measuring the relative position of two masses"
  VMT.Mechanics.Translational.Mass base(m = 10, s(fixed = true), v(fixed = true));
  VMT.Mechanics.Translational.Spring spring(c = 1e3, s_rel0 = 0.2);
  VMT.Mechanics.Translational.Mass slide(m = 1, s(start = 0.25, fixed = true), v(fixed = true));
  VMT.CNC.LinearScale scale(offset = 0.001);
equation
  connect(base.flange_b, spring.flange_a);
  connect(spring.flange_b, slide.flange_a);
  connect(base.flange_b, scale.scale);
  connect(slide.flange_b, scale.head);
end LinearScaleReading;

// Result:
// class LinearScaleReading "Linear scale measuring the relative position of two masses"
//   Real base.flange_a.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real base.flange_a.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real base.flange_b.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real base.flange_b.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real base.s(final quantity = "Length", final unit = "m", start = 0, fixed = true, stateSelect = base.stateSelect) "absolute position of the component";
//   parameter Real base.m(final quantity = "Mass", final unit = "kg", min = 0) = 10 "mass";
//   parameter StateSelect base.stateSelect = StateSelect.default "priority of s and v as states";
//   Real base.v(final quantity = "Velocity", final unit = "m/s", start = 0, fixed = true, stateSelect = base.stateSelect) "absolute velocity";
//   Real base.a(final quantity = "Acceleration", final unit = "m/s2", start = 0) "absolute acceleration";
//   Real spring.flange_a.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real spring.flange_a.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real spring.flange_b.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real spring.flange_b.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real spring.s_rel(final quantity = "Length", final unit = "m") "relative position, flange_b.s - flange_a.s";
//   Real spring.f(final quantity = "Force", final unit = "N") "force of the component on flange_b (and -f on flange_a); positive in tension";
//   parameter Real spring.c(final quantity = "TranslationalSpringConstant", final unit = "N/m", min = 0) = 1000.0 "stiffness";
//   parameter Real spring.s_rel0(final quantity = "Length", final unit = "m") = 0.2 "unstretched length";
//   Real slide.flange_a.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real slide.flange_a.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real slide.flange_b.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real slide.flange_b.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real slide.s(final quantity = "Length", final unit = "m", start = 0.25, fixed = true, stateSelect = slide.stateSelect) "absolute position of the component";
//   parameter Real slide.m(final quantity = "Mass", final unit = "kg", min = 0) = 1 "mass";
//   parameter StateSelect slide.stateSelect = StateSelect.default "priority of s and v as states";
//   Real slide.v(final quantity = "Velocity", final unit = "m/s", start = 0, fixed = true, stateSelect = slide.stateSelect) "absolute velocity";
//   Real slide.a(final quantity = "Acceleration", final unit = "m/s2", start = 0) "absolute acceleration";
//   parameter Real scale.offset(final quantity = "Length", final unit = "m") = 0.001 "reading at zero relative displacement (reference mark)";
//   Real scale.scale.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real scale.scale.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real scale.head.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real scale.head.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real scale.s(unit = "m") "measured position";
// equation
//   base.flange_a.s = base.s;
//   base.flange_b.s = base.s;
//   base.v = der(base.s);
//   base.a = der(base.v);
//   base.m * base.a = base.flange_a.f + base.flange_b.f;
//   spring.s_rel = spring.flange_b.s - spring.flange_a.s;
//   spring.flange_b.f = spring.f;
//   spring.flange_a.f = -spring.f;
//   spring.f = spring.c * (spring.s_rel - spring.s_rel0);
//   slide.flange_a.s = slide.s;
//   slide.flange_b.s = slide.s;
//   slide.v = der(slide.s);
//   slide.a = der(slide.v);
//   slide.m * slide.a = slide.flange_a.f + slide.flange_b.f;
//   scale.s = scale.head.s - scale.scale.s + scale.offset;
//   scale.scale.f = 0;
//   scale.head.f = 0;
//   base.flange_b.f + spring.flange_a.f + scale.scale.f = 0.0;
//   base.flange_b.s = spring.flange_a.s;
//   base.flange_b.s = scale.scale.s;
//   spring.flange_b.f + slide.flange_a.f = 0.0;
//   spring.flange_b.s = slide.flange_a.s;
//   slide.flange_b.f + scale.head.f = 0.0;
//   slide.flange_b.s = scale.head.s;
//   base.flange_a.f = 0.0;
// end LinearScaleReading;
// exit: 0
// endResult
