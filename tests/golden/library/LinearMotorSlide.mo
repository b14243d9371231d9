// vmtc: flatten -m LinearMotorSlide
// A linear motor with current command between the bed and a slide. Checked by hand: the motor force
// F = limit(kF*i) acts on the slide with +F (slide.flange_a.f = -motor.primary.f = F) and on the bed
// with -F (its reaction, in the flow sum of the bed flange).
model LinearMotorSlide "Linear motor between bed and slide, current command"
  VMT.Control.Step current(height = 10, startTime = 0.01);
  VMT.Drives.LinearMotor motor(currentCommand = true, kF = 110, F_max = 2000);
  VMT.Mechanics.Translational.Fixed bed;
  VMT.Mechanics.Translational.Mass slide(m = 150, s(fixed = true), v(fixed = true));
equation
  connect(current.y, motor.u);
  connect(motor.secondary, bed.flange);
  connect(motor.primary, slide.flange_a);
end LinearMotorSlide;

// Result:
// class LinearMotorSlide "Linear motor between bed and slide, current command"
//   Real current.y "output signal";
//   parameter Real current.height = 10 "height of the step";
//   parameter Real current.offset = 0 "output before the step";
//   parameter Real current.startTime(final quantity = "Time", final unit = "s") = 0.01 "time of the step";
//   parameter Boolean motor.currentCommand = true "true: the input u is a current [A]; false: u is the force or torque command";
//   final parameter Real motor.k(min = 0) = motor.kF "motor constant: force (N/A) or torque (N.m/A) per ampere";
//   final parameter Real motor.effortMax(min = 0) = motor.F_max "limit of the force or torque (from the peak current)";
//   Real motor.u "command: current [A] if currentCommand, else force [N] or torque [N.m]";
//   Real motor.i(final quantity = "ElectricCurrent", final unit = "A") "motor current";
//   parameter Real motor.kF(final quantity = "ForceConstant", final unit = "N/A", min = 0) = 110 "force constant";
//   parameter Real motor.F_max(final quantity = "Force", final unit = "N", min = 0) = 2000 "force limit (peak force)";
//   Real motor.secondary.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real motor.secondary.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real motor.primary.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real motor.primary.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real motor.F(final quantity = "Force", final unit = "N") "force on the primary in the direction of positive s (the secondary gets -F)";
//   parameter Real bed.s0(final quantity = "Length", final unit = "m") = 0 "position of the fixed flange";
//   Real bed.flange.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real bed.flange.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real slide.flange_a.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real slide.flange_a.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real slide.flange_b.s(final quantity = "Length", final unit = "m") "absolute position of the flange";
//   Real slide.flange_b.f(final quantity = "Force", final unit = "N") "cut force, positive into the component";
//   Real slide.s(final quantity = "Length", final unit = "m", start = 0, fixed = true, stateSelect = slide.stateSelect) "absolute position of the component";
//   parameter Real slide.m(final quantity = "Mass", final unit = "kg", min = 0) = 150 "mass";
//   parameter StateSelect slide.stateSelect = StateSelect.default "priority of s and v as states";
//   Real slide.v(final quantity = "Velocity", final unit = "m/s", start = 0, fixed = true, stateSelect = slide.stateSelect) "absolute velocity";
//   Real slide.a(final quantity = "Acceleration", final unit = "m/s2", start = 0) "absolute acceleration";
// protected
//   Real motor.effortLimit.y "output signal";
//   Real motor.effortLimit.u "input signal";
//   final parameter Real motor.effortLimit.uMax = motor.effortMax "upper limit";
//   final parameter Real motor.effortLimit.uMin = -motor.effortMax "lower limit";
// equation
//   current.y = current.offset + (if time < current.startTime then 0 else current.height);
//   motor.effortLimit.u = if motor.currentCommand then motor.k * motor.u else motor.u;
//   motor.i = motor.effortLimit.y / motor.k;
//   motor.F = motor.effortLimit.y;
//   motor.primary.f = -motor.F;
//   motor.secondary.f = motor.F;
//   assert(motor.effortLimit.uMax >= motor.effortLimit.uMin, "Limiter: uMax must not be smaller than uMin");
//   motor.effortLimit.y = if motor.effortLimit.u > motor.effortLimit.uMax then motor.effortLimit.uMax elseif motor.effortLimit.u < motor.effortLimit.uMin then motor.effortLimit.uMin else motor.effortLimit.u;
//   bed.flange.s = bed.s0;
//   slide.flange_a.s = slide.s;
//   slide.flange_b.s = slide.s;
//   slide.v = der(slide.s);
//   slide.a = der(slide.v);
//   slide.m * slide.a = slide.flange_a.f + slide.flange_b.f;
//   current.y = motor.u;
//   motor.secondary.f + bed.flange.f = 0.0;
//   motor.secondary.s = bed.flange.s;
//   motor.primary.f + slide.flange_a.f = 0.0;
//   motor.primary.s = slide.flange_a.s;
//   slide.flange_b.f = 0.0;
// end LinearMotorSlide;
// exit: 0
// endResult
