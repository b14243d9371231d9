// vmtc: check -m RC
// Hand count: source, resistor and capacitor have p.v, p.i, n.v, n.i, v, i = 6 unknowns each (18),
// the ground p.v, p.i (2): 20 unknowns; parameters R, C. Equations: 4 per one-port (12), ground 1,
// connection sets {s.p, r.p} 1 + 1, {r.n, c.p} 1 + 1, {c.n, s.n, g.p} 2 + 1: 7. 12 + 1 + 7 = 20.
// State candidates: c.v. Balanced.
// Structural analysis: aliases removed 10 = i = p.i of the three one-ports (3), g.p.v = 0 (1),
// the 4 potential equalities and the 2 two-member flow sums; 0 = p.i + n.i is not taken as an
// alias (the constant is on the left). Left: 10 equations, all explicit once c.v is a state.
connector Pin
  Real v;
  flow Real i;
end Pin;

partial model OnePort
  Pin p;
  Pin n;
  Real v;
  Real i;
equation
  v = p.v - n.v;
  0 = p.i + n.i;
  i = p.i;
end OnePort;

model Resistor
  extends OnePort;
  parameter Real R = 100;
equation
  R * i = v;
end Resistor;

model Capacitor
  extends OnePort;
  parameter Real C = 1e-3;
equation
  C * der(v) = i;
end Capacitor;

model Source
  extends OnePort;
equation
  v = sin(time);
end Source;

model Ground
  Pin p;
equation
  p.v = 0;
end Ground;

model RC
  Source s;
  Resistor r;
  Capacitor c;
  Ground g;
equation
  connect(s.p, r.p);
  connect(r.n, c.p);
  connect(c.n, s.n);
  connect(s.n, g.p);
end RC;

// Result:
// model RC
//   variables:        22 scalars (20 unknowns, 0 top-level inputs, 2 parameters, 0 constants)
//   state candidates: 1
//   equations:        20 (0 initial)
//   balanced:         yes
//   aliases removed:  10
//   index:            1 (0 equations differentiated)
//   states:           1: c.v
//   dummy derivatives: 0: none
//   blocks:           10 (10 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   1 conditions (0 given, 1 states at their start values), start values of the states
// exit: 0
// endResult
