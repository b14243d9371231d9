// vmtc: flatten -m CausalAcausal
// An output connected to a connector variable that is neither input nor output (MLS 9.3: causal
// variables connect only to causal variables).
connector RealOutput = output Real;
connector RealPort = Real;
block Src
  RealOutput y;
equation
  y = time;
end Src;
model Use
  RealPort p;
equation
  p = 1;
end Use;
model CausalAcausal
  Src src;
  Use use;
equation
  connect(src.y, use.p);
end CausalAcausal;

// Result:
// broken/c_causal_acausal.mo:20:3: error[C007]: 'src.y' is an output but 'use.p' is neither input nor output
//  20 |   connect(src.y, use.p);
//     |   ^~~~~~~~~~~~~~~~~~~~~
// help: causal connector variables connect only to input or output variables (MLS 9.3)
// 1 error found
// exit: 1
// endResult
