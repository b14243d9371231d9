// vmtc: --dump=blt -m Tearing
// A nonlinear algebraic loop of three equations: tearing iterates on one unknown and computes the
// other two from it (inner assignments), so the solver sees one equation instead of three.
model Tearing
  Real a, b, c;
equation
  a = b + sin(time);
  b = 2 * c - 1;
  c = a * a / 4 + 0.1;
end Tearing;

// Result:
// blt of Tearing: 1 blocks
//   1: implicit, 3 equations for a b c
//      0 = a - (b + sin(time))  // line 7
//      0 = b - (2.0 * c - 1.0)  // line 8
//      0 = c - ((a * a) / 4.0 + 0.1)  // line 9
//      torn: iterating on a
//        b := a - sin(time)  // line 7
//        c := (-1.0 - b) / (-2.0)  // line 8
// exit: 0
// endResult
