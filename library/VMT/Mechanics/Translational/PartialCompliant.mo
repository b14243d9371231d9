within VMT.Mechanics.Translational;
partial model PartialCompliant "Base of massless compliant components between two flanges"
  extends PartialTwoFlanges;
  Units.Length s_rel "relative position, flange_b.s - flange_a.s";
  Units.Force f "force of the component on flange_b (and -f on flange_a); positive in tension";
equation
  s_rel = flange_b.s - flange_a.s;
  flange_b.f = f;
  flange_a.f = -f;
  annotation(Documentation(info = "<html><p><code>s_rel = flange_b.s - flange_a.s</code>, <code>flange_b.f = f</code>, <code>flange_a.f = -f</code>: no mass, so the cut forces balance.</p></html>"));
end PartialCompliant;
