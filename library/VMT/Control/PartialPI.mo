within VMT.Control;
partial block PartialPI "Parameters and integral state shared by the PI controllers"
  extends SISO;
  parameter Real k = 1 "proportional gain";
  parameter Units.Time Ti(min = 0) = 1 "integral time (reset time)";
  parameter Real x_start = 0 "integral state at the start of the simulation";
  Real x "integral state (in units of the input u)";
initial equation
  x = x_start;
  annotation(Documentation(info = "<html><p>Proportional gain <code>k</code>, integral time <code>Ti</code> and the integral state <code>x</code>; the derived blocks add the equations.</p></html>"));
end PartialPI;
