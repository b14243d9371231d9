// vmtc: flatten -m FlowPotential
// A flow variable connected to a potential one of the same name (MLS 9.3).
connector P1
  Real v;
  flow Real i;
end P1;

connector P2
  Real v;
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
// broken/c_flow_potential.mo:25:3: error[C002]: 'a.p.i' is a flow variable but 'b.p.i' is a potential variable
//  25 |   connect(a.p, b.p);
//     |   ^~~~~~~~~~~~~~~~~
// help: flow variables can only be connected to flow variables (MLS 9.3)
// 1 error found
// exit: 1
// endResult
