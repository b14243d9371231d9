// vmtc: flatten -m VMT.Examples.SpringMass
// Checked by hand: 19 unknowns, 19 equations; suspension.flange_b.f + body.flange_a.f = 0 makes the
// spring force act on the mass as -f (restoring).

// Result:
// class VMT.Examples.SpringMass "Damped free oscillation of a mass on a spring, released from a displaced position"
//   parameter Real ground.s0(final quantity = "Length", final unit = "m") = 0 "position of the fixed flange";
//   Real ground.flange.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real ground.flange.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real suspension.flange_a.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real suspension.flange_a.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real suspension.flange_b.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real suspension.flange_b.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real suspension.s_rel(final quantity = "Length", final unit = "m", start = 0.01, fixed = true, stateSelect = suspension.stateSelect) "relative position, flange_b.s - flange_a.s";
//   Real suspension.f(final quantity = "Force", final unit = "N") "force of the component on flange_b (and -f on flange_a); positive in tension";
//   parameter StateSelect suspension.stateSelect = StateSelect.prefer "priority of s_rel and v_rel as states";
//   Real suspension.v_rel(final quantity = "Velocity", final unit = "m/s", start = 0, fixed = true, stateSelect = suspension.stateSelect) "relative speed, der(s_rel)";
//   parameter Real suspension.c(final quantity = "TranslationalSpringConstant", final unit = "N/m", min = 0) = 10000.0 "stiffness";
//   parameter Real suspension.d(final quantity = "TranslationalDampingConstant", final unit = "N.s/m", min = 0) = 20 "damping coefficient";
//   parameter Real suspension.s_rel0(final quantity = "Length", final unit = "m") = 0 "unstretched length";
//   Real body.flange_a.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real body.flange_a.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real body.flange_b.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real body.flange_b.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real body.s(final quantity = "Length", final unit = "m", start = 0, stateSelect = body.stateSelect) "absolute position of the component";
//   parameter Real body.m(final quantity = "Mass", final unit = "kg", min = 0) = 1 "mass";
//   parameter StateSelect body.stateSelect = StateSelect.default "priority of s and v as states";
//   Real body.v(final quantity = "Velocity", final unit = "m/s", start = 0, stateSelect = body.stateSelect) "absolute velocity";
//   Real body.a(final quantity = "Acceleration", final unit = "m/s2", start = 0) "absolute acceleration";
//   Real positionSensor.flange.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real positionSensor.flange.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real positionSensor.s(unit = "m") "absolute position of the flange";
// equation
//   ground.flange.s = ground.s0;
//   suspension.s_rel = suspension.flange_b.s - suspension.flange_a.s;
//   suspension.flange_b.f = suspension.f;
//   suspension.flange_a.f = -suspension.f;
//   suspension.v_rel = der(suspension.s_rel);
//   suspension.f = suspension.c * (suspension.s_rel - suspension.s_rel0) + suspension.d * suspension.v_rel;
//   body.flange_a.s = body.s;
//   body.flange_b.s = body.s;
//   body.v = der(body.s);
//   body.a = der(body.v);
//   body.m * body.a = body.flange_a.f + body.flange_b.f;
//   0 = positionSensor.flange.f;
//   positionSensor.s = positionSensor.flange.s;
//   ground.flange.f + suspension.flange_a.f = 0.0;
//   ground.flange.s = suspension.flange_a.s;
//   suspension.flange_b.f + body.flange_a.f = 0.0;
//   suspension.flange_b.s = body.flange_a.s;
//   body.flange_b.f + positionSensor.flange.f = 0.0;
//   body.flange_b.s = positionSensor.flange.s;
//   annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-04));
// end VMT.Examples.SpringMass;
// exit: 0
// endResult
