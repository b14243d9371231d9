// vmtc: flatten -m ConnectorWithArray
// A connector with an array element: connecting it equates the arrays element by element and
// sums each flow element separately.
connector Bus
  Real v[2];
  flow Real f[2];
end Bus;

model Node
  Bus b;
end Node;

model ConnectorWithArray
  Node x;
  Node y;
equation
  connect(x.b, y.b);
  x.b.v = {1, 2};
end ConnectorWithArray;

// Result:
// class ConnectorWithArray
//   Real x.b.v[2];
//   Real x.b.f[2];
//   Real y.b.v[2];
//   Real y.b.f[2];
// equation
//   x.b.v = {1, 2};
//   x.b.f[1] + y.b.f[1] = 0.0;
//   x.b.f[2] + y.b.f[2] = 0.0;
//   x.b.v[1] = y.b.v[1];
//   x.b.v[2] = y.b.v[2];
// end ConnectorWithArray;
// exit: 0
// endResult
