within VMT.Mechanics.Translational;
partial model PartialCompliantWithRelativeStates "Base of compliant components whose relative position and speed are preferred states"
  parameter StateSelect stateSelect = StateSelect.prefer "priority of s_rel and v_rel as states";
  extends PartialCompliant(s_rel(start = 0, stateSelect = stateSelect));
  Units.Velocity v_rel(start = 0, stateSelect = stateSelect) "relative speed, der(s_rel)";
equation
  v_rel = der(s_rel);
  annotation(Documentation(info = "<html><p>Adds <code>v_rel = der(s_rel)</code>. Relative states are numerically better than absolute ones for stiff couplings of moving bodies.</p></html>"));
end PartialCompliantWithRelativeStates;
