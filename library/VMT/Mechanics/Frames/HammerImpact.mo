within VMT.Mechanics.Frames;
model HammerImpact "An impact hammer's force pulse on a frame: half-sine or rectangular, peak F0, duration T, along a direction"
  parameter Real direction[3] = {1, 0, 0} "direction of the force in the body's axes (any length)";
  parameter Units.Force F0 = 500 "peak force";
  parameter Units.Time T(min = 0) = 1e-3 "duration of the pulse";
  parameter Units.Time startTime = 0 "when the hammer hits";
  parameter Boolean halfSine = true "true: F0 sin(pi (time - startTime) / T); false: a rectangular pulse of F0";
  Frame frame;
  Control.RealOutput F(unit = "N") "the force along the direction (the hammer's load cell)";
protected
  final parameter Real e[3] = direction / sqrt(direction * direction) "unit direction";
equation
  F = if time < startTime or time >= startTime + T then 0 elseif halfSine then F0 * sin(Constants.pi * (time - startTime) / T) else F0;
  frame.f = -F * e;
  frame.t = zeros(3);
  annotation(Documentation(info = "<html>
<p>The excitation of a hammer test (VMT paper, sect. 5.1.1): a pulse applied to the body at the
frame, its start and end as events so that the solver steps onto them. A half-sine of duration T
has its spectrum flat to within 3 dB up to about 0.6/T (1 ms: 600 Hz). Pair it with an
<code>Accelerometer</code> and divide the FFTs of acceleration and force for the FRF
(examples/hammer.py).</p>
</html>"));
end HammerImpact;
