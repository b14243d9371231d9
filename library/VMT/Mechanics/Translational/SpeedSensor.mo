within VMT.Mechanics.Translational;
model SpeedSensor "Ideal sensor of the absolute velocity of a flange"
  extends PartialAbsoluteSensor;
  Control.RealOutput v(unit = "m/s") "absolute velocity of the flange";
equation
  v = der(flange.s);
  annotation(Documentation(info = "<html><p><code>v = der(flange.s)</code>, <code>flange.f = 0</code>.</p></html>"));
end SpeedSensor;
