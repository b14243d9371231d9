// vmtc: flatten -m ComponentClass
// A record with a component of a model class and a connector with a component of a block class
// (MLS 4.7: record components are of record or type classes; connector components of connector,
// record or type classes).
model Body
  Real m = 1;
end Body;
block Gain
  parameter Real k = 1;
end Gain;
record Data
  Body b;
end Data;
connector Port
  Real v;
  flow Real i;
  Gain g;
end Port;
model ComponentClass
  Data d;
  Port p;
end ComponentClass;

// Result:
// broken/i_specialized_component_class.mo:12:3: error[I011]: component 'b' of record 'Data' has the model class 'Body'
//  12 |   Body b;
//     |   ^~~~
// help: a record contains only components of record and type classes (MLS 4.7)
// broken/i_specialized_component_class.mo:17:3: error[I011]: component 'g' of connector 'Port' has the block class 'Gain'
//  17 |   Gain g;
//     |   ^~~~
// help: a connector contains only components of connector, record and type classes (MLS 4.7)
// 2 errors found
// exit: 1
// endResult
