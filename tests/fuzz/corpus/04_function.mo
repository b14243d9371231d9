impure function f "external"
  input Real x[:];
  input Integer n = size(x, 1);
  output Real y;
  output Real z;
protected
  Real t;
algorithm
  y := 0;
  for i in 1:n loop
    y := y + x[i]^2;
  end for;
  while y > 10 loop
    y := y / 2;
    if y < 1 then break; end if;
  end while;
  (t, z) := g(y, m = 2);
  return;
end f;
