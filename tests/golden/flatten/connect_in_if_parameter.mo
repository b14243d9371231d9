// vmtc: flatten -m CI
// connect() inside an if-equation with a parameter condition: the branch is chosen during
// flattening, only its connection is made, and the connector of the discarded branch (c.p) is
// unconnected, so c.p.i = 0.
connector Pin
  Real v;
  flow Real i;
end Pin;
model P1
  Pin p;
end P1;
model CI
  parameter Boolean link = true;
  P1 a;
  P1 b;
  P1 c;
equation
  if link then
    connect(a.p, b.p);
  else
    connect(a.p, c.p);
  end if;
end CI;

// Result:
// class CI
//   parameter Boolean link = true;
//   Real a.p.v;
//   Real a.p.i;
//   Real b.p.v;
//   Real b.p.i;
//   Real c.p.v;
//   Real c.p.i;
// equation
//   a.p.i + b.p.i = 0.0;
//   a.p.v = b.p.v;
//   c.p.i = 0.0;
// end CI;
// exit: 0
// endResult
