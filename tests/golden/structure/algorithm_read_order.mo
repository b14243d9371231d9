// vmtc: --dump=blt -m AlgorithmReadOrder
// Statements that read a variable before another part of the section assigns it read the value
// the section starts it from (MLS 11.1.2): y reads n before the when-statement assigns it, so
// pre(n); the when-statement reads z before z := y assigns it, so z's start value z.start. The
// when-statement and the statements around it become separate equations with those reads.
model AlgorithmReadOrder
  discrete Integer n(start = 5);
  Real y;
  Real z(start = 3);
  discrete Real w(start = 0);
algorithm
  y := n * 10 + time;
  when sample(0, 1) then
    n := pre(n) + 1;
    w := z;
  end when;
  z := y;
end AlgorithmReadOrder;

// Result:
// blt of AlgorithmReadOrder: 4 blocks
//   1: n := AlgorithmReadOrder$algorithm1$when1$branch1(pre(n), z.start)  // line 13
//   2: w := AlgorithmReadOrder$algorithm1$when1$branch1$output2(pre(n), z.start)  // line 13
//   3: y := AlgorithmReadOrder$algorithm1(pre(n), time)  // line 11
//   4: z := AlgorithmReadOrder$algorithm1$output2(pre(n), time)  // line 11
// exit: 0
// endResult
