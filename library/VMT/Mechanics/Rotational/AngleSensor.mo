within VMT.Mechanics.Rotational;
model AngleSensor "Ideal sensor of the absolute angle of a flange"
  extends PartialAbsoluteSensor;
  Control.RealOutput phi(unit = "rad") "absolute angle of the flange";
equation
  phi = flange.phi;
  annotation(Documentation(info = "<html><p><code>phi = flange.phi</code>, <code>flange.tau = 0</code>.</p></html>"));
end AngleSensor;
