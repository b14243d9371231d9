// vmtc: flatten -m FT
// A final attribute in a short type definition cannot be changed where the type is used.
type Len = Real(final unit = "m");
model FT
  Len x(unit = "s") = 1;
end FT;

// Result:
// broken/m_final_attribute.mo:5:9: error[M002]: 'unit' is final and cannot be modified
//  5 |   Len x(unit = "s") = 1;
//    |         ^~~~~~~~~~
// help: remove this modification; the element was declared or modified with 'final' (MLS 7.2.6)
// 1 error found
// exit: 1
// endResult
