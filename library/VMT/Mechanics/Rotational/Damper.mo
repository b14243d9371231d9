within VMT.Mechanics.Rotational;
model Damper "Linear torsional viscous damper"
  extends PartialCompliantWithRelativeStates;
  parameter Units.RotationalDampingConstant d(min = 0) = 0 "damping coefficient";
equation
  tau = d*w_rel;
  annotation(Documentation(info = "<html><p><code>tau = d*w_rel</code>, <code>w_rel = der(phi_rel)</code>.</p></html>"));
end Damper;
