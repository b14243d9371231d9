// vmtc: flatten -m Twice
// The same element modified twice in one modification (MLS 7.2.5).
model Twice
  Real x(start = 1, start = 2);
end Twice;

// Result:
// broken/m_twice.mo:4:21: error[M003]: 'start' is modified twice in the same modification
//  4 |   Real x(start = 1, start = 2);
//    |                     ^~~~~~~~~
// help: keep only one modification of each element (MLS 7.2.5)
// 1 error found
// exit: 1
// endResult
