// vmtc: flatten -m ShortConnector
// Short connector classes with a causality prefix (connector RealInput = input Real) used for block
// ports; connecting an output to an input gives the potential equality.
connector RealInput = input Real;
connector RealOutput = output Real;

block Source
  RealOutput y;
equation
  y = time;
end Source;

block Sink
  RealInput u;
  Real z;
equation
  z = u;
end Sink;

model ShortConnector
  Source s;
  Sink k;
equation
  connect(s.y, k.u);
end ShortConnector;

// Result:
// class ShortConnector
//   Real s.y;
//   Real k.u;
//   Real k.z;
// equation
//   s.y = time;
//   k.z = k.u;
//   s.y = k.u;
// end ShortConnector;
// exit: 0
// endResult
