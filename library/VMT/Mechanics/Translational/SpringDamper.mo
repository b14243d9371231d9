within VMT.Mechanics.Translational;
model SpringDamper "Linear spring and linear damper in parallel"
  extends PartialCompliantWithRelativeStates;
  parameter Units.TranslationalSpringConstant c(min = 0) = 1 "stiffness";
  parameter Units.TranslationalDampingConstant d(min = 0) = 0 "damping coefficient";
  parameter Units.Length s_rel0 = 0 "unstretched length";
equation
  f = c*(s_rel - s_rel0) + d*v_rel;
  annotation(Documentation(info = "<html><p><code>f = c*(s_rel - s_rel0) + d*v_rel</code>.</p></html>"));
end SpringDamper;
