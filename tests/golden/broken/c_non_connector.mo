// vmtc: flatten -m NonConnector
// connect() takes connectors only (MLS 9.1).
connector Pin
  Real v;
  flow Real i;
end Pin;

model A
  Pin p;
  Real x;
end A;

model NonConnector
  A a;
  A b;
equation
  connect(a.x, b.p);
end NonConnector;

// Result:
// broken/c_non_connector.mo:17:11: error[C004]: 'a.x' is not a connector
//  17 |   connect(a.x, b.p);
//     |           ^~~
// help: connect() takes two connectors (MLS 9.1)
// 1 error found
// exit: 1
// endResult
