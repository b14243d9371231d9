within VMT.Mechanics.Translational;
model Spring "Linear spring"
  extends PartialCompliant;
  parameter Units.TranslationalSpringConstant c(min = 0) = 1 "stiffness";
  parameter Units.Length s_rel0 = 0 "unstretched length";
equation
  f = c*(s_rel - s_rel0);
  annotation(Documentation(info = "<html><p><code>f = c*(s_rel - s_rel0)</code>.</p></html>"));
end Spring;
