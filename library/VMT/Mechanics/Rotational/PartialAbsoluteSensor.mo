within VMT.Mechanics.Rotational;
partial model PartialAbsoluteSensor "Base of ideal sensors of an absolute quantity of one rotational flange"
  Flange_a flange "flange whose motion is measured";
equation
  0 = flange.tau;
  annotation(Documentation(info = "<html><p>An ideal sensor exerts no torque: <code>flange.tau = 0</code>.</p></html>"));
end PartialAbsoluteSensor;
