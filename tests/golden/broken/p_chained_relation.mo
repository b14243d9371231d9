// vmtc: flatten -m ChainedRelation
// Relations do not chain in Modelica (MLS 3.5): a < b < c is a syntax error.
model ChainedRelation
  Boolean b = 1 < time < 3;
end ChainedRelation;

// Result:
// broken/p_chained_relation.mo:4:24: error[P001]: syntax error: unexpected '<', expected ';', ',', '(', '[', '.', ...
//  4 |   Boolean b = 1 < time < 3;
//    |                        ^
// 1 error found
// exit: 1
// endResult
