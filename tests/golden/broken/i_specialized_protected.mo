// vmtc: flatten -m SpecializedProtected
// Protected elements in a record and a connector (MLS 4.7: only public sections are allowed).
record Data
  Real a;
protected
  Real b;
end Data;
connector Pin
  Real v;
  flow Real i;
protected
  parameter Real w = 1;
end Pin;
model SpecializedProtected
  Data d;
  Pin p;
end SpecializedProtected;

// Result:
// broken/i_specialized_protected.mo:6:8: error[I007]: 'b' is protected, but record 'Data' can have public elements only
//  6 |   Real b;
//    |        ^
// help: move it to the public section (MLS 4.7)
// broken/i_specialized_protected.mo:12:18: error[I007]: 'w' is protected, but connector 'Pin' can have public elements only
//  12 |   parameter Real w = 1;
//     |                  ^
// help: move it to the public section (MLS 4.7)
// 2 errors found
// exit: 1
// endResult
