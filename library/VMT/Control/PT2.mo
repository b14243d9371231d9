within VMT.Control;
block PT2 "Second-order lag with natural frequency f0 and damping ratio D"
  extends SISO;
  parameter Real k = 1 "static gain";
  parameter Units.Frequency f0(min = 0) = 1 "natural frequency";
  parameter Units.DampingRatio D = 1 "damping ratio";
  parameter Real y_start = 0 "output at the start of the simulation";
  parameter Real yd_start = 0 "derivative of the output at the start of the simulation";
  final parameter Units.AngularFrequency w0 = 2*Constants.pi*f0 "natural angular frequency";
  Real yd "derivative of the output";
initial equation
  y = y_start;
  yd = yd_start;
equation
  der(y) = yd;
  der(yd) = w0^2*(k*u - y) - 2*D*w0*yd;
  annotation(Documentation(info = "<html><p>Transfer function <code>k*w0^2/(s^2 + 2*D*w0*s + w0^2)</code>, <code>w0 = 2*pi*f0</code>; starts at <code>y_start</code> with the slope <code>yd_start</code> (0: at rest), as <code>Modelica.Blocks.Continuous.SecondOrder</code>.</p></html>"));
end PT2;
