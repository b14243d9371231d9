within VMT.Mechanics.Translational;
model AccelerationSensor "Ideal sensor of the absolute acceleration of a flange"
  extends PartialAbsoluteSensor;
  Control.RealOutput a(unit = "m/s2") "absolute acceleration of the flange";
protected
  Units.Velocity v "absolute velocity of the flange";
equation
  v = der(flange.s);
  a = der(v);
  annotation(Documentation(info = "<html><p><code>a = der(der(flange.s))</code> through the protected velocity <code>v</code>; <code>flange.f = 0</code>.</p></html>"));
end AccelerationSensor;
