// vmtc: flatten -m SpecializedPrefixes
// Prefixes a record or connector component cannot have (MLS 4.7: record elements have no input,
// output, inner, outer or flow prefix; connector elements are not inner or outer).
record Data
  input Real a;
  flow Real b;
end Data;
connector Plug
  Real v;
  flow Real i;
  inner parameter Real scale = 1;
end Plug;
model SpecializedPrefixes
  Data d;
  Plug p;
end SpecializedPrefixes;

// Result:
// broken/i_specialized_prefixes.mo:5:14: error[I008]: component 'a' of record 'Data' cannot be declared 'input'
//  5 |   input Real a;
//    |              ^
// help: record components have no input, output, flow, inner or outer prefix (MLS 4.7)
// broken/i_specialized_prefixes.mo:6:13: error[I008]: component 'b' of record 'Data' cannot be declared 'flow'
//  6 |   flow Real b;
//    |             ^
// help: record components have no input, output, flow, inner or outer prefix (MLS 4.7)
// broken/i_specialized_prefixes.mo:11:24: error[I008]: component 'scale' of connector 'Plug' cannot be declared 'inner'
//  11 |   inner parameter Real scale = 1;
//     |                        ^~~~~
// help: connector components cannot be inner or outer (MLS 4.7)
// 3 errors found
// exit: 1
// endResult
