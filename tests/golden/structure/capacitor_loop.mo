// vmtc: check -m CapacitorLoop
// Two capacitors in series with an ideal voltage source: a loop of capacitors and a source, so
// v1 + v2 = V(t) ties the two capacitor voltages. Reference (circuit theory): 1 state; the loop
// constraint is differentiated once to reach der(v1) and der(v2): index 2.
model CapacitorLoop
  parameter Real C1 = 1e-3, C2 = 2e-3, V0 = 1;
  Real v1(start = 0.5), v2, i;
equation
  C1 * der(v1) = i;
  C2 * der(v2) = i;
  v1 + v2 = V0 * sin(time);
end CapacitorLoop;

// Result:
// model CapacitorLoop
//   variables:        6 scalars (3 unknowns, 0 top-level inputs, 3 parameters, 0 constants)
//   state candidates: 2
//   equations:        3 (0 initial)
//   balanced:         yes
//   aliases removed:  0
//   index:            2 (1 equations differentiated)
//   states:           1: v2
//   dummy derivatives: 1: der(v1)
//   blocks:           2 (1 explicit assignments)
//   implicit system:  3 equations, 1 algebraic loops (largest 3), torn to 1 iteration variables
//   initialization:   1 conditions (0 given, 1 states at their start values), start values of the states
// exit: 0
// endResult
