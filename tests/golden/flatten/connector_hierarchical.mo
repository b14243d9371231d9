// vmtc: flatten -m HC
// A hierarchical connector (a connector with an array of sub-connectors): connecting whole plugs
// pairs every leaf, connecting one sub-connector joins that set, so a.plug.phase[2], b.plug.phase[2]
// and c.plug.phase[1] form one 3-way set; the unconnected flows c.plug.phase[2].i = 0 and
// c.plug.iRef = 0 (MLS 9.2). The plug is balanced (MLS 9.3.1): ref pairs with iRef.
connector Pin
  Real v;
  flow Real i;
end Pin;
connector Plug
  Pin phase[2];
  Real ref;
  flow Real iRef;
end Plug;
model Dev
  Plug plug;
equation
  plug.phase[1].v = 1;
end Dev;
model HC
  Dev a;
  Dev b;
  Dev c;
equation
  connect(a.plug, b.plug);
  connect(a.plug.phase[2], c.plug.phase[1]);
end HC;

// Result:
// class HC
//   Real a.plug.phase[1].v;
//   Real a.plug.phase[1].i;
//   Real a.plug.phase[2].v;
//   Real a.plug.phase[2].i;
//   Real a.plug.ref;
//   Real a.plug.iRef;
//   Real b.plug.phase[1].v;
//   Real b.plug.phase[1].i;
//   Real b.plug.phase[2].v;
//   Real b.plug.phase[2].i;
//   Real b.plug.ref;
//   Real b.plug.iRef;
//   Real c.plug.phase[1].v;
//   Real c.plug.phase[1].i;
//   Real c.plug.phase[2].v;
//   Real c.plug.phase[2].i;
//   Real c.plug.ref;
//   Real c.plug.iRef;
// equation
//   a.plug.phase[1].v = 1;
//   b.plug.phase[1].v = 1;
//   c.plug.phase[1].v = 1;
//   a.plug.iRef + b.plug.iRef = 0.0;
//   a.plug.phase[1].i + b.plug.phase[1].i = 0.0;
//   a.plug.phase[1].v = b.plug.phase[1].v;
//   a.plug.phase[2].i + b.plug.phase[2].i + c.plug.phase[1].i = 0.0;
//   a.plug.phase[2].v = b.plug.phase[2].v;
//   a.plug.phase[2].v = c.plug.phase[1].v;
//   a.plug.ref = b.plug.ref;
//   c.plug.phase[2].i = 0.0;
//   c.plug.iRef = 0.0;
// end HC;
// exit: 0
// endResult
