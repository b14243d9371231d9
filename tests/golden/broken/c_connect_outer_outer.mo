// vmtc: flatten -m Top
// connect() between connectors of two outer elements (MLS 9.3: a connect-equation shall not
// connect two connectors of outer elements).
connector Pin
  Real v;
  flow Real i;
end Pin;
model Node
  Pin p;
end Node;
model Wiring
  outer Node a;
  outer Node b;
equation
  connect(a.p, b.p);
end Wiring;
model Top
  inner Node a;
  inner Node b;
  Wiring w;
end Top;

// Result:
// broken/c_connect_outer_outer.mo:15:3: error[C009]: connect(a.p, b.p) connects two connectors of outer elements
//  15 |   connect(a.p, b.p);
//     |   ^~~~~~~~~~~~~~~~~
// help: connect at least one connector of a component of this model; the inner elements can be connected where they are declared (MLS 9.3)
// 1 error found
// exit: 1
// endResult
