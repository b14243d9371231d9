within VMT.Mechanics.Rotational;
partial model PartialCompliant "Base of massless torsionally compliant components"
  extends PartialTwoFlanges;
  Units.Angle phi_rel "relative rotation angle, flange_b.phi - flange_a.phi";
  Units.Torque tau "torque of the component on flange_b (and -tau on flange_a)";
equation
  phi_rel = flange_b.phi - flange_a.phi;
  flange_b.tau = tau;
  flange_a.tau = -tau;
  annotation(Documentation(info = "<html><p><code>phi_rel = flange_b.phi - flange_a.phi</code>, <code>flange_b.tau = tau</code>, <code>flange_a.tau = -tau</code>.</p></html>"));
end PartialCompliant;
