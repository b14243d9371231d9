within VMT.Mechanics.Rotational;
model IdealGear "Ideal, backlash-free gear with a fixed housing"
  extends PartialTwoFlanges;
  parameter Real ratio = 1 "transmission ratio, flange_a.phi/flange_b.phi (input speed over output speed)";
equation
  flange_a.phi = ratio*flange_b.phi;
  0 = ratio*flange_a.tau + flange_b.tau;
  annotation(Documentation(info = "<html><p><code>flange_a.phi = ratio*flange_b.phi</code>, <code>0 = ratio*flange_a.tau + flange_b.tau</code>: no inertia, no losses, no backlash; the reaction torque acts on the inertial frame.</p></html>"));
end IdealGear;
