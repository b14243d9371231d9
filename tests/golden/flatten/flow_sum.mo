// vmtc: flatten -m FlowSum
// Connecting three inside connectors: the potentials become equal and the flows sum to zero, each
// with sign + because all three are inside connectors (MLS 9.2).
connector Pin
  Real v;
  flow Real i;
end Pin;

model OnePort
  Pin p;
  parameter Real R = 1;
equation
  p.v = R * p.i;
end OnePort;

model FlowSum
  OnePort a(R = 1);
  OnePort b(R = 2);
  OnePort c(R = 3);
equation
  connect(a.p, b.p);
  connect(b.p, c.p);
end FlowSum;

// Result:
// class FlowSum
//   Real a.p.v;
//   Real a.p.i;
//   parameter Real a.R = 1;
//   Real b.p.v;
//   Real b.p.i;
//   parameter Real b.R = 2;
//   Real c.p.v;
//   Real c.p.i;
//   parameter Real c.R = 3;
// equation
//   a.p.v = a.R * a.p.i;
//   b.p.v = b.R * b.p.i;
//   c.p.v = c.R * c.p.i;
//   a.p.i + b.p.i + c.p.i = 0.0;
//   a.p.v = b.p.v;
//   a.p.v = c.p.v;
// end FlowSum;
// exit: 0
// endResult
