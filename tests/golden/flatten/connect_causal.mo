// vmtc: flatten -m Top
// Causal connectors through a wrapper block: an outside input feeds an inside input and an
// inside output feeds an outside output (allowed, MLS 9.3); the potential equalities join the
// chain s.y -> w.u -> w.g.u and w.g.y -> w.y -> g2.u; each connection set has one source, the
// inside output s.y, the public outside input w.u or the inside output w.g.y.
connector RealInput = input Real;
connector RealOutput = output Real;
block Src
  RealOutput y;
equation
  y = time;
end Src;
block Gain
  RealInput u;
  RealOutput y;
equation
  y = 2 * u;
end Gain;
block Wrap
  RealInput u;
  RealOutput y;
  Gain g;
equation
  connect(u, g.u);
  connect(g.y, y);
end Wrap;
model Top
  Src s;
  Wrap w;
  Gain g2;
equation
  connect(s.y, w.u);
  connect(w.y, g2.u);
end Top;

// Result:
// class Top
//   Real s.y;
//   Real w.u;
//   Real w.y;
//   Real w.g.u;
//   Real w.g.y;
//   Real g2.u;
//   Real g2.y;
// equation
//   s.y = time;
//   w.g.y = 2 * w.g.u;
//   g2.y = 2 * g2.u;
//   s.y = w.u;
//   w.y = g2.u;
//   w.u = w.g.u;
//   w.g.y = w.y;
// end Top;
// exit: 0
// endResult
