// vmtc: flatten -m CD2
// A conditional connector (the optional heat port pattern): in r1 the port is disabled, so its
// connect() is removed; in r2 it exists, is connected to the outside connector h, and the
// if-equation on the same parameter keeps its equation (MLS 4.4.5).
connector Pin
  Real v;
  flow Real i;
end Pin;
model Res
  parameter Boolean useHeat = false;
  Pin p;
  Pin n;
  Pin heat if useHeat;
equation
  p.i + n.i = 0;
  p.v - n.v = p.i;
  if useHeat then
    heat.i = 0;
  end if;
end Res;
model CD2
  Res r1;
  Res r2(useHeat = true);
  Pin h;
equation
  connect(r1.heat, h);
  connect(r2.heat, h);
end CD2;

// Result:
// class CD2
//   parameter Boolean r1.useHeat = false;
//   Real r1.p.v;
//   Real r1.p.i;
//   Real r1.n.v;
//   Real r1.n.i;
//   parameter Boolean r2.useHeat = true;
//   Real r2.p.v;
//   Real r2.p.i;
//   Real r2.n.v;
//   Real r2.n.i;
//   Real r2.heat.v;
//   Real r2.heat.i;
//   Real h.v;
//   Real h.i;
// equation
//   r1.p.i + r1.n.i = 0;
//   r1.p.v - r1.n.v = r1.p.i;
//   r2.p.i + r2.n.i = 0;
//   r2.p.v - r2.n.v = r2.p.i;
//   r2.heat.i = 0;
//   r2.heat.i - h.i = 0.0;
//   r2.heat.v = h.v;
//   r1.p.i = 0.0;
//   r1.n.i = 0.0;
//   r2.p.i = 0.0;
//   r2.n.i = 0.0;
// end CD2;
// exit: 0
// endResult
