within VMT.Control;
block PT1 "First-order lag: T*der(y) + y = k*u"
  extends SISO;
  parameter Real k = 1 "static gain";
  parameter Units.Time T(min = 0) = 1 "time constant";
  parameter Real y_start = 0 "output at the start of the simulation";
initial equation
  y = y_start;
equation
  T*der(y) + y = k*u;
  annotation(Documentation(info = "<html><p>Transfer function <code>k/(T*s + 1)</code>.</p></html>"));
end PT1;
