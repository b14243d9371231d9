model Circuit
  Resistor r1(R = 10), r2(R = 20);
  Ground g;
equation
  connect(r1.n, r2.p);
  connect(r2.n, g.p) annotation(Line(points = {{0, 0}, {10, 10}}));
  for i in 1:3 loop
    connect(a[i].n, b[i].p);
  end for;
end Circuit;
