within VMT.Mechanics.Rotational;
model SpeedSensor "Ideal sensor of the absolute angular velocity of a flange"
  extends PartialAbsoluteSensor;
  Control.RealOutput w(unit = "rad/s") "absolute angular velocity of the flange";
equation
  w = der(flange.phi);
  annotation(Documentation(info = "<html><p><code>w = der(flange.phi)</code>, <code>flange.tau = 0</code>.</p></html>"));
end SpeedSensor;
