// vmtc: flatten -m TwoOutputs
// Two outputs of sub-blocks connected together (MLS 9.3).
connector RealOutput = output Real;

block Src
  RealOutput y;
equation
  y = time;
end Src;

model TwoOutputs
  Src s1;
  Src s2;
equation
  connect(s1.y, s2.y);
end TwoOutputs;

// Result:
// broken/c_two_outputs.mo:15:3: error[C003]: connect(s1.y, s2.y) joins two sources of one signal: the output 's1.y' and the output 's2.y'
//  15 |   connect(s1.y, s2.y);
//     |   ^~~~~~~~~~~~~~~~~~~
// help: a connection set has at most one source, an inside output or a public outside input (MLS 9.3)
// 1 error found
// exit: 1
// endResult
