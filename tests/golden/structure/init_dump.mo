// vmtc: --dump=init -m InitDump
// The initialization problem: an initial equation on a derivative, a fixed start value of an
// algebraic variable, and a state nothing else determines, which keeps its start value.
model InitDump
  Real x(start = 2);
  Real y;
  Real z(start = 4, fixed = true);
  Real w(start = 5);
equation
  der(x) = 1 - x;
  der(y) = -y + z;
  z = 2 * w;
  der(w) = -w;
initial equation
  der(x) = 0;
end InitDump;

// Result:
// initialization of InitDump: 3 conditions, solved as a system with the equations
//   initial equation: 0 = der(x)  // line 15
//   fixed start: 0 = z - z.start  // line 7
//   state start: 0 = y  // line 6
// exit: 0
// endResult
