within VMT.Mechanics.Rotational;
model Spring "Linear torsional spring"
  extends PartialCompliant;
  parameter Units.RotationalSpringConstant c(min = 0) = 1e5 "torsional stiffness";
  parameter Units.Angle phi_rel0 = 0 "unstretched relative angle";
equation
  tau = c*(phi_rel - phi_rel0);
  annotation(Documentation(info = "<html><p><code>tau = c*(phi_rel - phi_rel0)</code>.</p></html>"));
end Spring;
