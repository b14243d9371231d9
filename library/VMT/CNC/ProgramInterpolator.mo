within VMT.CNC;
block ProgramInterpolator "CNC interpolator: a G-code program's setpoints of the linear axes X, Y, Z and the rotary axes A, B, C, spindle speed and tool"
  parameter String programFile "G-code file (RS-274 milling subset), relative to the working directory of the run";
  parameter Units.Position origin[3] = {0, 0, 0} "machine position of the program's zero (work offset)";
  parameter Units.Velocity velocityLimit[3](each min = 0) = {1, 1, 1} "axis velocity limits (rapid traverse)";
  parameter Units.Acceleration accelerationLimit[3](each min = 0) = {10, 10, 10} "axis acceleration limits";
  parameter Units.Jerk jerkLimit[3](each min = 0) = {100, 100, 100} "axis jerk limits";
  parameter Units.Angle rotaryOrigin[3] = {0, 0, 0} "machine position of the rotary axes' program zero";
  parameter Units.AngularVelocity rotaryVelocityLimit[3](each min = 0) = {10, 10, 10} "velocity limits of A, B, C";
  parameter Units.AngularAcceleration rotaryAccelerationLimit[3](each min = 0) = {50, 50, 50} "acceleration limits of A, B, C";
  parameter Real rotaryJerkLimit[3](each unit = "rad/s3", each min = 0) = {1000, 1000, 1000} "jerk limits of A, B, C";
  parameter Units.Length contourTolerance(min = 0) = 1e-5 "largest rounding of corners and arcs";
  parameter Real feedOverride(min = 0) = 1 "factor on the programmed feeds (not on rapids)";
  parameter Units.Time toolChangeTime(min = 0) = 0 "machine at rest while a tool is changed";
  final parameter Units.Time programDuration = Interpolation.duration(program) "until the motion rests at the program's end";
  Control.RealOutput s[3](each unit = "m") "position setpoints X, Y, Z (machine coordinates)";
  Control.RealOutput v[3](each unit = "m/s") "velocity setpoints (feedforward)";
  Control.RealOutput a[3](each unit = "m/s2") "acceleration setpoints (feedforward)";
  Control.RealOutput angle[3](each unit = "rad") "position setpoints of the rotary axes A, B, C";
  Control.RealOutput angularVelocity[3](each unit = "rad/s") "velocity setpoints of A, B, C";
  Control.RealOutput angularAcceleration[3](each unit = "rad/s2") "acceleration setpoints of A, B, C";
  Control.RealOutput spindleSpeed(unit = "rad/s") "spindle speed command";
  Control.IntegerOutput tool "tool in the spindle";
  final parameter Interpolation.Program program = Interpolation.Program(programFile, origin[1], origin[2], origin[3],
    rotaryOrigin[1], rotaryOrigin[2], rotaryOrigin[3], velocityLimit[1], velocityLimit[2], velocityLimit[3],
    rotaryVelocityLimit[1], rotaryVelocityLimit[2], rotaryVelocityLimit[3], accelerationLimit[1], accelerationLimit[2],
    accelerationLimit[3], rotaryAccelerationLimit[1], rotaryAccelerationLimit[2], rotaryAccelerationLimit[3], jerkLimit[1],
    jerkLimit[2], jerkLimit[3], rotaryJerkLimit[1], rotaryJerkLimit[2], rotaryJerkLimit[3], contourTolerance, feedOverride,
    toolChangeTime)
    "the planned program, for Interpolation.contourError and the other queries";
equation
  for i in 1:3 loop
    s[i] = Interpolation.setpoint(program, i, 0, time);
    v[i] = Interpolation.setpoint(program, i, 1, time);
    a[i] = Interpolation.setpoint(program, i, 2, time);
    angle[i] = Interpolation.setpoint(program, 3 + i, 0, time);
    angularVelocity[i] = Interpolation.setpoint(program, 3 + i, 1, time);
    angularAcceleration[i] = Interpolation.setpoint(program, 3 + i, 2, time);
  end for;
  spindleSpeed = Interpolation.spindleSpeed(program, time);
  tool = Interpolation.tool(program, time);
  annotation(Documentation(info = "<html>
<p>The program is read and planned once, when the model starts (a bad program stops the run with
the program's line numbers before the first step). The setpoints are evaluated exactly at any time
from the plan: a look-ahead over the whole program chooses the speed of each block and corner, and
two moving-average filters in series make every axis's motion jerk-limited (docs/cnc.md). A
straight rest-to-rest block follows the 7-segment S-curve of <code>SCurveSetpoint</code>. Sampled
position controllers (<code>CascadeController</code>) sample <code>s</code>; the feedforward
signals <code>v</code> and <code>a</code> are continuous, as a drive's fine interpolation makes
them. Connect <code>s[i]</code>, <code>v[i]</code>, <code>a[i]</code> to the axis controllers of X,
Y and Z, and <code>angle[i]</code>, <code>angularVelocity[i]</code>, <code>angularAcceleration[i]</code> to
those of the rotary axes A, B, C (axis interpolation: rotary axes move linearly along each block,
no tool-centre-point transformation).</p>
</html>"));
end ProgramInterpolator;
