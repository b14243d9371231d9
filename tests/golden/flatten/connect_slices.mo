// vmtc: flatten -m ConnectSlices
// connect() of array slices pairs m.p[1:2] with k.p[2:3]; unconnected inside flows, also of
// array connector elements, get f = 0; connect(p, n) of two outside connectors gives the flow sum
// with both signs -, and at the top x.p, x.n are inside and unconnected, so x.p.i = 0, x.n.i = 0
// (MLS 9.2).
connector Pin
  Real v;
  flow Real i;
end Pin;
connector Bus
  Real v[2];
  flow Real f[2];
end Bus;
model Multi
  parameter Integer n = 3;
  Pin p[n];
  Bus b;
end Multi;
model Box
  Pin p;
  Pin n;
equation
  connect(p, n);
end Box;
model ConnectSlices
  Multi m(n = 2);
  Multi k;
  Box x;
equation
  connect(m.p[1:2], k.p[2:3]);
end ConnectSlices;

// Result:
// class ConnectSlices
//   parameter Integer m.n = 2;
//   Real m.p[1].v;
//   Real m.p[1].i;
//   Real m.p[2].v;
//   Real m.p[2].i;
//   Real m.b.v[2];
//   Real m.b.f[2];
//   parameter Integer k.n = 3;
//   Real k.p[1].v;
//   Real k.p[1].i;
//   Real k.p[2].v;
//   Real k.p[2].i;
//   Real k.p[3].v;
//   Real k.p[3].i;
//   Real k.b.v[2];
//   Real k.b.f[2];
//   Real x.p.v;
//   Real x.p.i;
//   Real x.n.v;
//   Real x.n.i;
// equation
//   m.p[1].i + k.p[2].i = 0.0;
//   m.p[1].v = k.p[2].v;
//   m.p[2].i + k.p[3].i = 0.0;
//   m.p[2].v = k.p[3].v;
//   -x.p.i - x.n.i = 0.0;
//   x.p.v = x.n.v;
//   m.b.f[1] = 0.0;
//   m.b.f[2] = 0.0;
//   k.p[1].i = 0.0;
//   k.b.f[1] = 0.0;
//   k.b.f[2] = 0.0;
//   x.p.i = 0.0;
//   x.n.i = 0.0;
// end ConnectSlices;
// exit: 0
// endResult
