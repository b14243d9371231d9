within VMT.Mechanics.Translational;
model PositionSensor "Ideal sensor of the absolute position of a flange"
  extends PartialAbsoluteSensor;
  Control.RealOutput s(unit = "m") "absolute position of the flange";
equation
  s = flange.s;
  annotation(Documentation(info = "<html><p><code>s = flange.s</code>, <code>flange.f = 0</code>.</p></html>"));
end PositionSensor;
