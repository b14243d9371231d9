// vmtc: flatten -m Circuit
// A sub-model port connected through to an inner component: in Wrapper, 'p' is an outside
// connector (sign -) and 'r.p' an inside one (sign +); at the top, w.p is inside (MLS 9.2).
connector Pin
  Real v;
  flow Real i;
end Pin;

model Resistor
  parameter Real R = 1;
  Pin p;
  Pin n;
equation
  p.v - n.v = R * p.i;
  p.i + n.i = 0;
end Resistor;

model Wrapper
  Pin p;
  Pin n;
  Resistor r(R = 10);
equation
  connect(p, r.p);
  connect(r.n, n);
end Wrapper;

model Ground
  Pin p;
equation
  p.v = 0;
end Ground;

model Circuit
  Wrapper w;
  Ground g;
equation
  connect(w.n, g.p);
end Circuit;

// Result:
// class Circuit
//   Real w.p.v;
//   Real w.p.i;
//   Real w.n.v;
//   Real w.n.i;
//   parameter Real w.r.R = 10;
//   Real w.r.p.v;
//   Real w.r.p.i;
//   Real w.r.n.v;
//   Real w.r.n.i;
//   Real g.p.v;
//   Real g.p.i;
// equation
//   w.r.p.v - w.r.n.v = w.r.R * w.r.p.i;
//   w.r.p.i + w.r.n.i = 0;
//   g.p.v = 0;
//   w.n.i + g.p.i = 0.0;
//   w.n.v = g.p.v;
//   -w.p.i + w.r.p.i = 0.0;
//   w.p.v = w.r.p.v;
//   w.r.n.i - w.n.i = 0.0;
//   w.r.n.v = w.n.v;
//   w.p.i = 0.0;
// end Circuit;
// exit: 0
// endResult
