within VMT.Mechanics.Translational;
model Damper "Linear viscous damper"
  extends PartialCompliantWithRelativeStates;
  parameter Units.TranslationalDampingConstant d(min = 0) = 0 "damping coefficient";
equation
  f = d*v_rel;
  annotation(Documentation(info = "<html><p><code>f = d*v_rel</code>, <code>v_rel = der(s_rel)</code>.</p></html>"));
end Damper;
