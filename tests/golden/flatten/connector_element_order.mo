// vmtc: flatten -m CO
// Connector elements are matched by name, not by position (MLS 9.3): PinA {v, i} connects to
// PinB {i, v}.
connector PinA
  Real v;
  flow Real i;
end PinA;
connector PinB
  flow Real i;
  Real v;
end PinB;
model MA
  PinA p;
end MA;
model MB
  PinB p;
end MB;
model CO
  MA a;
  MB b;
equation
  connect(a.p, b.p);
end CO;

// Result:
// class CO
//   Real a.p.v;
//   Real a.p.i;
//   Real b.p.i;
//   Real b.p.v;
// equation
//   a.p.i + b.p.i = 0.0;
//   a.p.v = b.p.v;
// end CO;
// exit: 0
// endResult
