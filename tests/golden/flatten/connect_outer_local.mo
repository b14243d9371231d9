// vmtc: flatten -m Top
// A connector of an outer element connected to one of a local component (allowed, MLS 9.3; only
// two outer connectors may not be joined): the set holds the inner a.p and w.c.p, both inside.
connector Pin
  Real v;
  flow Real i;
end Pin;
model Node
  Pin p;
end Node;
model Wiring
  outer Node a;
  Node c;
equation
  connect(a.p, c.p);
end Wiring;
model Top
  inner Node a;
  Wiring w;
equation
  a.p.v = 1;
end Top;

// Result:
// class Top
//   Real a.p.v;
//   Real a.p.i;
//   Real w.c.p.v;
//   Real w.c.p.i;
// equation
//   a.p.v = 1;
//   a.p.i + w.c.p.i = 0.0;
//   a.p.v = w.c.p.v;
// end Top;
// exit: 0
// endResult
