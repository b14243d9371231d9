within VMT.Mechanics.Rotational;
partial model PartialCompliantWithRelativeStates "Base of torsionally compliant components whose relative angle and speed are preferred states"
  parameter StateSelect stateSelect = StateSelect.prefer "priority of phi_rel and w_rel as states";
  extends PartialCompliant(phi_rel(start = 0, stateSelect = stateSelect));
  Units.AngularVelocity w_rel(start = 0, stateSelect = stateSelect) "relative angular velocity, der(phi_rel)";
equation
  w_rel = der(phi_rel);
  annotation(Documentation(info = "<html><p>Adds <code>w_rel = der(phi_rel)</code>.</p></html>"));
end PartialCompliantWithRelativeStates;
