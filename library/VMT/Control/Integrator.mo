within VMT.Control;
block Integrator "Integrate the input signal"
  extends SISO;
  parameter Real k = 1 "integrator gain [1/s]";
  parameter Real y_start = 0 "output at the start of the simulation";
initial equation
  y = y_start;
equation
  der(y) = k*u;
  annotation(Documentation(info = "<html><p><code>der(y) = k*u</code>, <code>y(t0) = y_start</code>.</p></html>"));
end Integrator;
