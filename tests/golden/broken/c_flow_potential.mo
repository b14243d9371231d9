// vmtc: flatten -m FlowPotential
// A flow variable connected to a potential one of the same name (MLS 9.3); both connectors are
// balanced (MLS 9.3.1), P2 has its flow and potential the other way round.
connector P1
  Real v;
  flow Real i;
end P1;

connector P2
  flow Real v;
  Real i;
end P2;

model A
  P1 p;
end A;

model B
  P2 p;
end B;

model FlowPotential
  A a;
  B b;
equation
  connect(a.p, b.p);
end FlowPotential;

// Result:
// broken/c_flow_potential.mo:26:3: error[C002]: 'a.p.i' is a flow variable but 'b.p.i' is a potential variable
//  26 |   connect(a.p, b.p);
//     |   ^~~~~~~~~~~~~~~~~
// help: flow variables can only be connected to flow variables (MLS 9.3)
// 1 error found
// exit: 1
// endResult
