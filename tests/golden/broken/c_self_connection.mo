// vmtc: flatten -m Self
// connect() of a connector to itself.
connector Pin
  Real v;
  flow Real i;
end Pin;
model P1
  Pin p;
end P1;
model Self
  P1 a;
equation
  connect(a.p, a.p);
end Self;

// Result:
// broken/c_self_connection.mo:13:3: error[C005]: connect(a.p, a.p) connects a connector to itself
//  13 |   connect(a.p, a.p);
//     |   ^~~~~~~~~~~~~~~~~
// help: remove this connect(); it adds no equation
// 1 error found
// exit: 1
// endResult
