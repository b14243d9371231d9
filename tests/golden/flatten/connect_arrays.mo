// vmtc: flatten -m ConnectArrays
// connect() of whole arrays of connectors pairs them element by element, and a for-equation over
// connect() is unrolled (MLS 9.1).
connector Pin
  Real v;
  flow Real i;
end Pin;

model Multi
  Pin p[2];
equation
  p[1].v = 1;
  p[2].v = 2;
end Multi;

model ConnectArrays
  Multi a;
  Multi b;
  Multi c;
equation
  connect(a.p, b.p);
  for k in 1:2 loop
    connect(b.p[k], c.p[k]);
  end for;
end ConnectArrays;

// Result:
// class ConnectArrays
//   Real a.p[1].v;
//   Real a.p[1].i;
//   Real a.p[2].v;
//   Real a.p[2].i;
//   Real b.p[1].v;
//   Real b.p[1].i;
//   Real b.p[2].v;
//   Real b.p[2].i;
//   Real c.p[1].v;
//   Real c.p[1].i;
//   Real c.p[2].v;
//   Real c.p[2].i;
// equation
//   a.p[1].v = 1;
//   a.p[2].v = 2;
//   b.p[1].v = 1;
//   b.p[2].v = 2;
//   c.p[1].v = 1;
//   c.p[2].v = 2;
//   a.p[1].i + b.p[1].i + c.p[1].i = 0.0;
//   a.p[1].v = b.p[1].v;
//   a.p[1].v = c.p[1].v;
//   a.p[2].i + b.p[2].i + c.p[2].i = 0.0;
//   a.p[2].v = b.p[2].v;
//   a.p[2].v = c.p[2].v;
// end ConnectArrays;
// exit: 0
// endResult
