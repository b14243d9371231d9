// vmtc: flatten -m SpecializedSections
// Equations in a connector and a record (MLS 4.7: neither may contain equations or algorithms).
connector Pin
  Real v;
  flow Real i;
equation
  v = 1;
end Pin;
record Data
  Real a;
equation
  a = 1;
end Data;
model SpecializedSections
  Pin pin;
  Data r;
end SpecializedSections;

// Result:
// broken/i_specialized_sections.mo:7:3: error[I006]: connector 'Pin' cannot have equations or algorithms
//  7 |   v = 1;
//    |   ^~~~~
// help: a connector only declares components (MLS 4.7)
// broken/i_specialized_sections.mo:12:3: error[I006]: record 'Data' cannot have equations or algorithms
//  12 |   a = 1;
//     |   ^~~~~
// help: a record only declares components (MLS 4.7)
// 2 errors found
// exit: 1
// endResult
