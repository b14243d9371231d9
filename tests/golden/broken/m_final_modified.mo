// vmtc: flatten -m FinalModified
// Modifying a final element (MLS 7.2.6).
model Base
  final parameter Real k = 1;
end Base;

model FinalModified
  Base b(k = 2);
end FinalModified;

// Result:
// broken/m_final_modified.mo:8:10: error[M002]: 'k' is final and cannot be modified
//  8 |   Base b(k = 2);
//    |          ^~~~~
// help: remove this modification; the element was declared or modified with 'final' (MLS 7.2.6)
// 1 error found
// exit: 1
// endResult
