// vmtc: flatten -m SetSources
// Two signal sources in one connection set, built by two connect()s (MLS 9.3: a set of causal
// variables holds at most one inside output or one public outside input): the outputs s1.y and
// s2.y reach k.u through two connections, and the block TwoInputs joins its two public inputs.
connector RealInput = input Real;
connector RealOutput = output Real;
block Src
  RealOutput y;
equation
  y = time;
end Src;
block Sink
  RealInput u;
end Sink;
block TwoInputs
  RealInput u1;
  RealInput u2;
  Sink k;
equation
  connect(u1, k.u);
  connect(u2, k.u);
end TwoInputs;
model SetSources
  Src s1;
  Src s2;
  Src s3;
  Sink k;
  TwoInputs t;
equation
  connect(s1.y, k.u);
  connect(k.u, s2.y);
  connect(s3.y, t.u1);
end SetSources;

// Result:
// broken/c_connection_set_sources.mo:31:3: error[C003]: connect(k.u, s2.y) joins two sources of one signal: the output 's1.y' and the output 's2.y'
//  31 |   connect(k.u, s2.y);
//     |   ^~~~~~~~~~~~~~~~~~
// help: a connection set has at most one source, an inside output or a public outside input (MLS 9.3)
// broken/c_connection_set_sources.mo:21:3: error[C003]: connect(u2, k.u) joins two sources of one signal: the input 't.u2' and the input 't.u1'
//  21 |   connect(u2, k.u);
//     |   ^~~~~~~~~~~~~~~~
// help: a connection set has at most one source, an inside output or a public outside input (MLS 9.3)
// 2 errors found
// exit: 1
// endResult
