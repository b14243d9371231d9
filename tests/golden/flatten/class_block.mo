// vmtc: flatten -m ClassBlock
// A block: top-level input and output keep their causality; those of a block component do not.
block Gain
  parameter Real k = 3;
  input Real u;
  output Real y;
equation
  y = k * u;
end Gain;

block ClassBlock
  input Real u;
  output Real y;
  Gain g(k = 4);
equation
  g.u = u;
  y = g.y;
end ClassBlock;

// Result:
// class ClassBlock
//   input Real u;
//   output Real y;
//   parameter Real g.k = 4;
//   Real g.u;
//   Real g.y;
// equation
//   g.u = u;
//   y = g.y;
//   g.y = g.k * g.u;
// end ClassBlock;
// exit: 0
// endResult
