// The interpolator's rotary axes: a block that moves X and A together, then a block of C alone;
// the rotary origins shift the machine angles.
model RotaryAxes
  VMT.CNC.ProgramInterpolator cnc(programFile = "rotary.nc", origin = {0.1, 0, 0}, rotaryOrigin = {0, 0, 0.1},
    accelerationLimit = {5, 5, 5}, jerkLimit = {100, 100, 100});
  output Real a = cnc.angle[1] "A [rad]";
  output Real c = cnc.angle[3] "C [rad]";
  output Real x = cnc.s[1] "X [m]";
  output Real wa = cnc.angularVelocity[1] "A rate [rad/s]";
  output Real vx = cnc.v[1] "X rate [m/s]";
end RotaryAxes;
