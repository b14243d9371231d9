within VMT.Mechanics.Translational;
partial model PartialAbsoluteSensor "Base of ideal sensors of an absolute quantity of one flange"
  Flange_a flange "flange whose motion is measured";
equation
  0 = flange.f;
  annotation(Documentation(info = "<html><p>An ideal sensor exerts no force: <code>flange.f = 0</code>.</p></html>"));
end PartialAbsoluteSensor;
