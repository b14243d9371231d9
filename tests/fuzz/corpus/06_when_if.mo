model Bouncing
  parameter Real e = 0.8;
  Real h(start = 1), v;
  discrete Integer n(start = 0);
  Boolean flying = true;
equation
  der(h) = v;
  der(v) = if flying then -9.81 elseif h > 0 then 0 else 1;
  when h <= 0 and not initial() then
    reinit(v, -e*pre(v));
    n = pre(n) + 1;
  elsewhen time > 10 then
    terminate("done");
  end when;
  if n > 3 then
    assert(h >= -1e-3, "below ground", AssertionLevel.warning);
  else
  end if;
end Bouncing;
