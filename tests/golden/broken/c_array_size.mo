// vmtc: flatten -m ArraySize
// Connecting arrays of connectors of different sizes.
connector Pin
  Real v;
  flow Real i;
end Pin;

model M2
  Pin p[2];
end M2;

model M3
  Pin p[3];
end M3;

model ArraySize
  M2 a;
  M3 b;
equation
  connect(a.p, b.p);
end ArraySize;

// Result:
// broken/c_array_size.mo:20:3: error[C001]: connect(a.p, b.p) joins 2 connectors with 3
//  20 |   connect(a.p, b.p);
//     |   ^~~~~~~~~~~~~~~~~
// help: connect arrays of the same size
// 1 error found
// exit: 1
// endResult
