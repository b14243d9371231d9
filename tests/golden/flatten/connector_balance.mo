// vmtc: flatten -m Balanced
// Balanced connectors (MLS 9.3.1): potentials and flows pair up; parameters, inputs and outputs
// do not count, arrays count their scalars.
connector Plug
  parameter Integer m = 2;
  Real v[m];
  flow Real i[m];
end Plug;
connector Frame
  input Real r;
  output Real s;
  Real phi;
  flow Real tau;
end Frame;
connector RealInput = input Real;
model Balanced
  Plug p;
  Frame f;
  RealInput u;
equation
  p.v = {1, 2};
  f.phi = u;
  f.s = 0;
end Balanced;

// Result:
// class Balanced
//   parameter Integer p.m = 2;
//   Real p.v[2];
//   Real p.i[2];
//   Real f.r;
//   Real f.s;
//   Real f.phi;
//   Real f.tau;
//   input Real u;
// equation
//   p.v = {1, 2};
//   f.phi = u;
//   f.s = 0;
// end Balanced;
// exit: 0
// endResult
