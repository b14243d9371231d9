within VMT.CNC;
model LinearScale "Linear scale (ruler): position of the reading head relative to the scale body"
  parameter Units.Position offset = 0 "reading at zero relative displacement (reference mark)";
  Mechanics.Translational.Flange_a scale "scale body, mounted on the frame that carries it (e.g. the bed)";
  Mechanics.Translational.Flange_b head "reading head, mounted on the moving frame (e.g. the table)";
  Control.RealOutput s(unit = "m") "measured position";
equation
  s = head.s - scale.s + offset;
  scale.f = 0;
  head.f = 0;
  annotation(Documentation(info = "<html>
<p><code>s = head.s - scale.s + offset</code>; an optical scale exerts no force on either frame. It
measures the relative motion of two successive frames where it is mounted, so the compliance
between the motor and the measured point lies inside the position loop (VMT paper, sect. 2.3).
Ideal: no quantization, no interpolation error.</p>
</html>"));
end LinearScale;
