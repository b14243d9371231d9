within VMT.Control;
block Gain "Multiply the input by a constant gain"
  extends SISO;
  parameter Real k = 1 "gain";
equation
  y = k*u;
  annotation(Documentation(info = "<html><p><code>y = k*u</code>.</p></html>"));
end Gain;
