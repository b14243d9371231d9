model Mods
  extends Base(final k = 2, each x(start = 0) = 3, sub(a.b = 1 "doc")) annotation(IconMap);
  inner outer Component c if enabled;
  Real z := 3;
  Real[2, 3] w(each fixed = true);
  annotation(Documentation(info = "<html></html>"), Icon(graphics = {Rectangle(extent = {{-1, -1}, {1, 1}})}));
end Mods;
