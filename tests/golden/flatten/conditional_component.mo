// vmtc: flatten -m ConditionalComponent
// A conditional component with a false condition vanishes with its equations and the connect()
// equations that name it; one with a true condition is kept and connected (MLS 4.4.5).
connector Pin
  Real v;
  flow Real i;
end Pin;

model Res
  Pin p;
  Pin n;
equation
  p.i + n.i = 0;
  p.v - n.v = p.i;
end Res;

model ConditionalComponent
  parameter Boolean useA = true;
  parameter Boolean useB = false;
  Res a if useA;
  Res b if useB;
  Res c;
equation
  connect(a.n, c.p);
  connect(b.n, c.p);
end ConditionalComponent;

// Result:
// class ConditionalComponent
//   parameter Boolean useA = true;
//   parameter Boolean useB = false;
//   Real a.p.v;
//   Real a.p.i;
//   Real a.n.v;
//   Real a.n.i;
//   Real c.p.v;
//   Real c.p.i;
//   Real c.n.v;
//   Real c.n.i;
// equation
//   a.p.i + a.n.i = 0;
//   a.p.v - a.n.v = a.p.i;
//   c.p.i + c.n.i = 0;
//   c.p.v - c.n.v = c.p.i;
//   a.n.i + c.p.i = 0.0;
//   a.n.v = c.p.v;
//   a.p.i = 0.0;
//   c.n.i = 0.0;
// end ConditionalComponent;
// exit: 0
// endResult
