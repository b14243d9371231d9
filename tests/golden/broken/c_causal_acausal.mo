// vmtc: flatten -m CausalAcausal
// An output connected to a connector variable that is neither input nor output (MLS 9.3: causal
// variables connect only to causal variables). Both connectors are balanced (one potential, one
// flow variable), so only the causality differs.
connector Out
  output Real y;
  Real v;
  flow Real i;
end Out;
connector Other
  Real y;
  input Real v;
  flow Real i;
end Other;
model A
  Out p;
equation
  p.y = time;
  p.v = 1;
end A;
model B
  Other q;
equation
  q.y = 2;
end B;
model CausalAcausal
  A a;
  B b;
equation
  connect(a.p, b.q);
end CausalAcausal;

// Result:
// broken/c_causal_acausal.mo:30:3: error[C007]: 'b.q.v' is an input but 'a.p.v' is neither input nor output
//  30 |   connect(a.p, b.q);
//     |   ^~~~~~~~~~~~~~~~~
// help: causal connector variables connect only to input or output variables (MLS 9.3)
// 1 error found
// exit: 1
// endResult
