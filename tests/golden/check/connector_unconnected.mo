// vmtc: check -m Unconnected
// Hand count: two resistors r1, r2 with p.v, p.i, n.v, n.i (8) and a ground g.p.v, g.p.i (2): 10
// unknowns. Equations: 2 per resistor (4), the ground 1, connect(g.p, r1.p) 1 + 1,
// connect(r1.n, r2.p) 1 + 1, and the unconnected inside flow r2.n.i = 0: 10. Balanced. (The
// ground matters: without it the count is still balanced, but no equation fixes the absolute
// potential, so the system is structurally singular.)
// Structural analysis: aliases removed 8 = g.p.v = 0, r2.n.i = 0, the two connection sets (2 + 2)
// and p.i + n.i = 0 of both resistors; the two resistor laws are left, both explicit.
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

model Ground
  Pin p;
equation
  p.v = 0;
end Ground;

model Unconnected
  Resistor r1;
  Resistor r2;
  Ground g;
equation
  connect(g.p, r1.p);
  connect(r1.n, r2.p);
end Unconnected;

// Result:
// model Unconnected
//   variables:        12 scalars (10 unknowns, 0 top-level inputs, 2 parameters, 0 constants)
//   state candidates: 0
//   equations:        10 (0 initial)
//   balanced:         yes
//   aliases removed:  8
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           2 (2 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
