// vmtc: flatten -m ClassConnector
// A connector with a potential and a flow variable used by a component; the unconnected inside
// flow gets pin.i = 0 (MLS 9.2), the potential stays free.
connector Pin
  Real v;
  flow Real i;
end Pin;

model Ground
  Pin p;
equation
  p.v = 0;
end Ground;

model ClassConnector
  Ground g;
end ClassConnector;

// Result:
// class ClassConnector
//   Real g.p.v;
//   Real g.p.i;
// equation
//   g.p.v = 0;
//   g.p.i = 0.0;
// end ClassConnector;
// exit: 0
// endResult
