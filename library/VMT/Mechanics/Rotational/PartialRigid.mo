within VMT.Mechanics.Rotational;
partial model PartialRigid "Base of rigid rotating components: both flanges at the angle phi"
  extends PartialTwoFlanges;
  Units.Angle phi "absolute rotation angle of the component";
equation
  flange_a.phi = phi;
  flange_b.phi = phi;
  annotation(Documentation(info = "<html><p><code>flange_a.phi = phi</code>, <code>flange_b.phi = phi</code>.</p></html>"));
end PartialRigid;
