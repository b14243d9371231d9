within VMT.Mechanics.Translational;
partial model PartialTwoFlanges "Base of components with two translational flanges"
  Flange_a flange_a "left flange";
  Flange_b flange_b "right flange";
  annotation(Documentation(info = "<html><p>Declares <code>flange_a</code> and <code>flange_b</code>.</p></html>"));
end PartialTwoFlanges;
