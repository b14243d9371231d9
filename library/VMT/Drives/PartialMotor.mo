within VMT.Drives;
partial model PartialMotor "Command input, ideal current loop and limit shared by the motors"
  parameter Boolean currentCommand = false "true: the input u is a current [A]; false: u is the force or torque command";
  parameter Real k(min = 0) "motor constant: force (N/A) or torque (N.m/A) per ampere";
  parameter Real effortMax(min = 0) "limit of the force or torque (from the peak current)";
  Control.RealInput u "command: current [A] if currentCommand, else force [N] or torque [N.m]";
  Units.Current i "motor current";
protected
  Control.Limiter effortLimit(final uMax = effortMax, final uMin = -effortMax) "limit of the generated force or torque";
equation
  effortLimit.u = if currentCommand then k*u else u;
  i = effortLimit.y/k;
  annotation(Documentation(info = "<html>
<p>The current loop is ideal: the generated force or torque is <code>limit(k*u)</code> for a
current command or <code>limit(u)</code> for a force or torque command, limited to
<code>&plusmn;effortMax</code>; <code>i</code> is the current that produces it. The derived motors
bind <code>k</code> and <code>effortMax</code> to their physically typed parameters.</p>
</html>"));
end PartialMotor;
