// vmtc: flatten -m CC
// Connectors whose array elements differ in size (MLS 9.3: matching elements need the same
// dimensions).
connector B2
  Real v[2];
  flow Real i[2];
end B2;
connector B3
  Real v[3];
  flow Real i[3];
end B3;
model M2
  B2 b;
end M2;
model M3
  B3 b;
end M3;
model CC
  M2 x;
  M3 y;
equation
  connect(x.b, y.b);
end CC;

// Result:
// broken/c_connector_array_dims.mo:22:3: error[C001]: incompatible connectors in connect(x.b, y.b): {i[1], i[2], v[1], v[2]} vs {i[1], i[2], i[3], v[1], v[2], v[3]}
//  22 |   connect(x.b, y.b);
//     |   ^~~~~~~~~~~~~~~~~
// help: connected connectors need the same components (MLS 9.3)
// 1 error found
// exit: 1
// endResult
