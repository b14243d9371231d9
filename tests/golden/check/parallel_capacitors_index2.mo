// vmtc: check -m TwoCaps
// Two capacitors in parallel: 12 unknowns (p.v, p.i, n.v, n.i, v per capacitor, g.p.v, g.p.i),
// 12 equations (3 per capacitor, ground 1, sets {c1.p, c2.p} 1 + 1, {c1.n, c2.n, g.p} 2 + 1).
// Aliases removed 7:
// c1.p.v = c2.p.v, c1.p.i + c2.p.i = 0, c1.n.v = c2.n.v, c1.n.v = g.p.v, g.p.v = 0 and
// p.i + n.i = 0 of both capacitors. Both capacitor voltages equal c1.p.v, so only one of the two
// state candidates can be a state: index 2, the two v = p.v - n.v equations are differentiated,
// c1.p.v is the state and der(c1.v), der(c2.v) are dummy derivatives; the currents and
// derivatives form one linear loop of 4; g.p.i = 0 (no source).
connector Pin
  Real v;
  flow Real i;
end Pin;
model Capacitor
  parameter Real C = 1;
  Pin p;
  Pin n;
  Real v(start = 1);
equation
  v = p.v - n.v;
  p.i + n.i = 0;
  C * der(v) = p.i;
end Capacitor;
model Ground
  Pin p;
equation
  p.v = 0;
end Ground;
model TwoCaps
  Capacitor c1;
  Capacitor c2(C = 2);
  Ground g;
equation
  connect(c1.p, c2.p);
  connect(c1.n, c2.n);
  connect(c1.n, g.p);
end TwoCaps;

// Result:
// model TwoCaps
//   variables:        14 scalars (12 unknowns, 0 top-level inputs, 2 parameters, 0 constants)
//   state candidates: 2
//   equations:        12 (0 initial)
//   balanced:         yes
//   aliases removed:  7
//   index:            2 (2 equations differentiated)
//   states:           1: c1.p.v
//   dummy derivatives: 2: der(c1.v), der(c2.v)
//   blocks:           4 (3 explicit assignments)
//   implicit system:  4 equations, 1 algebraic loops (largest 4), torn to 1 iteration variables
//   initialization:   1 conditions (0 given, 1 states at their start values), start values of the states
// exit: 0
// endResult
