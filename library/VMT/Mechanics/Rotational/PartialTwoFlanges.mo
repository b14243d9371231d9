within VMT.Mechanics.Rotational;
partial model PartialTwoFlanges "Base of components with two rotational flanges"
  Flange_a flange_a "driving flange";
  Flange_b flange_b "driven flange";
  annotation(Documentation(info = "<html><p>Declares <code>flange_a</code> and <code>flange_b</code>.</p></html>"));
end PartialTwoFlanges;
