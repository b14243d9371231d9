// vmtc: flatten -m StreamUse
// 'stream' connectors are outside the supported subset (U001).
connector FluidPort
  Real p;
  flow Real m_flow;
  stream Real h_outflow;
end FluidPort;

model StreamUse
  FluidPort port;
end StreamUse;

// Result:
// broken/u_stream.mo:6:3: error[U001]: not supported: stream
//  6 |   stream Real h_outflow;
//    |   ^~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
