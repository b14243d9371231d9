within VMT.Mechanics.Rotational;
model SpringDamper "Linear torsional spring and damper in parallel"
  extends PartialCompliantWithRelativeStates;
  parameter Units.RotationalSpringConstant c(min = 0) = 1e5 "torsional stiffness";
  parameter Units.RotationalDampingConstant d(min = 0) = 0 "damping coefficient";
  parameter Units.Angle phi_rel0 = 0 "unstretched relative angle";
equation
  tau = c*(phi_rel - phi_rel0) + d*w_rel;
  annotation(Documentation(info = "<html><p><code>tau = c*(phi_rel - phi_rel0) + d*w_rel</code>.</p></html>"));
end SpringDamper;
