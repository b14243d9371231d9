within VMT.CNC;
block CurrentLoop "Current (force) loop of a drive: PI controller on the motor's electrical lag, in force units"
  extends Control.SISO;
  parameter Units.Time T_el(min = 0) = 2e-3 "electrical time constant of the motor winding, L/R";
  parameter Real Kp(min = 0) = 10 "proportional gain (force per force error): the closed loop lags by T_el/Kp";
  parameter Units.Time Ti(min = 0) = T_el "integral time; T_el cancels the winding's pole";
  Control.Feedback currentError "force (current) setpoint minus the force the winding makes";
  Control.PI controller(final k = Kp, final Ti = Ti) "current controller; its output is the winding voltage, scaled to force";
  Control.PT1 winding(final k = 1, final T = T_el) "the motor winding: L di/dt + R i = v, scaled by the force constant";
equation
  connect(u, currentError.u1);
  connect(winding.y, currentError.u2);
  connect(currentError.y, controller.u);
  connect(controller.y, winding.u);
  connect(winding.y, y);
  annotation(Documentation(info = "<html>
<p>In force units (force = force constant times current): the winding is the lag
<code>T_el*der(F) + F = u</code> (<code>u</code>: the voltage times kF/R), the controller
<code>u = Kp*(e + 1/Ti*integral(e))</code> on <code>e = F_set - F</code>. With <code>Ti = T_el</code>
(the usual tuning, pole-zero cancellation) the closed loop is <code>F/F_set = 1/(1 + s*T_el/Kp)</code>:
a step is followed by <code>1 - exp(-t*Kp/T_el)</code>. The motor's back-EMF and the voltage limit
of the power stage are left out (the drive's EMF feedforward compensates the first).</p>
</html>"));
end CurrentLoop;
