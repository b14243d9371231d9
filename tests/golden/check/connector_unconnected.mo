// vmtc: check -m Unconnected
// Hand count: two resistors r1, r2 with p.v, p.i, n.v, n.i = 8 unknowns; equations: 2 per resistor
// (4), connect(r1.n, r2.p) 1 + 1, and unconnected inside flows r1.p.i = 0, r2.n.i = 0: 8.
// Balanced (the potentials r1.p.v and r2.n.v are then determined through the resistors).
connector Pin
  Real v;
  flow Real i;
end Pin;

model Resistor
  parameter Real R = 1;
  Pin p;
  Pin n;
equation
  p.v - n.v = R * p.i;
  p.i + n.i = 0;
end Resistor;

model Unconnected
  Resistor r1;
  Resistor r2;
equation
  connect(r1.n, r2.p);
end Unconnected;

// Result:
// model Unconnected
//   variables:        10 scalars (8 unknowns, 0 top-level inputs, 2 parameters, 0 constants)
//   state candidates: 0
//   equations:        8 (0 initial)
//   balanced:         yes
// exit: 0
// endResult
