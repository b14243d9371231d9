// vmtc: --dump=blt -m Cascade
// A cascade x1' = -x1, x2' = x1 - x2, y = x2 + 1: all blocks explicit, in dependency order.
model Cascade
  Real x1(start = 1), x2(start = 0), y;
equation
  der(x1) = -x1;
  der(x2) = x1 - x2;
  y = x2 + 1;
end Cascade;

// Result:
// blt of Cascade: 3 blocks
//   1: der(x1) := -x1  // line 6
//   2: der(x2) := x1 - x2  // line 7
//   3: y := 1.0 + x2  // line 8
// exit: 0
// endResult
