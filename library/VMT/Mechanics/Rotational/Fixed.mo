within VMT.Mechanics.Rotational;
model Fixed "Rotational flange fixed in the inertial frame at angle phi0"
  parameter Units.Angle phi0 = 0 "angle of the fixed flange";
  Flange_b flange "fixed flange";
equation
  flange.phi = phi0;
  annotation(Documentation(info = "<html><p><code>flange.phi = phi0</code>.</p></html>"));
end Fixed;
