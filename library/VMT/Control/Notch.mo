within VMT.Control;
block Notch "Second-order notch (band-stop) filter"
  extends SISO;
  parameter Units.Frequency f0(min = 0) = 100 "notch (centre) frequency";
  parameter Units.DampingRatio Dz = 0.02 "damping ratio of the numerator: depth, gain at f0 is Dz/Dp";
  parameter Units.DampingRatio Dp = 0.5 "damping ratio of the denominator: width of the notch";
  final parameter Units.AngularFrequency w0 = 2*Constants.pi*f0 "centre angular frequency";
  Real x1 "first filter state";
  Real x2 "second filter state (derivative of x1)";
initial equation
  x1 = 0;
  x2 = 0;
equation
  der(x1) = x2;
  der(x2) = u - w0^2*x1 - 2*Dp*w0*x2;
  y = u + 2*(Dz - Dp)*w0*x2;
  annotation(Documentation(info = "<html>
<p>Transfer function <code>(s^2 + 2*Dz*w0*s + w0^2)/(s^2 + 2*Dp*w0*s + w0^2)</code>, <code>w0 = 2*pi*f0</code>,
in controllable canonical form: <code>x2 = s/(den)*u</code>, so <code>y = u + 2*(Dz - Dp)*w0*x2</code>.
Unit gain at low and high frequencies, gain <code>Dz/Dp</code> at <code>f0</code> (the band-stop
type of the Siemens 840D current setpoint filter).</p>
</html>"));
end Notch;
