within VMT.Control;
block PI "Proportional-integral controller y = k*(u + 1/Ti*integral(u))"
  extends PartialPI;
equation
  der(x) = u/Ti;
  y = k*(u + x);
  annotation(Documentation(info = "<html><p>Transfer function <code>k*(1 + 1/(Ti*s))</code>: <code>der(x) = u/Ti</code>, <code>y = k*(u + x)</code>. No output limit; see <code>LimitedPI</code>.</p></html>"));
end PI;
