within VMT.Mechanics.Translational;
partial model PartialRigid "Base of rigid components: both flanges at the component position s"
  extends PartialTwoFlanges;
  Units.Position s "absolute position of the component";
equation
  flange_a.s = s;
  flange_b.s = s;
  annotation(Documentation(info = "<html><p><code>flange_a.s = s</code>, <code>flange_b.s = s</code> (a component of zero length).</p></html>"));
end PartialRigid;
