// vmtc: flatten -m P
// Protected elements cannot be modified from outside their class (MLS 7.2).
model Inner
  Real a = 1;
protected
  Real b = 2;
end Inner;
model P
  Inner d(b = 5);
end P;

// Result:
// broken/m_protected_modified.mo:9:11: error[M005]: 'b' is protected in 'Inner' and cannot be modified here
//  9 |   Inner d(b = 5);
//    |           ^~~~~
// help: only public elements can be modified from outside (MLS 7.2); protected ones only in an extends clause
// 1 error found
// exit: 1
// endResult
