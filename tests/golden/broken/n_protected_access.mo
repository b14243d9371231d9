// vmtc: flatten -m P
// Protected elements cannot be accessed with dot notation from outside their class (MLS 4.1).
model Inner
  Real a = 1;
protected
  Real b = 2;
end Inner;
model P
  Inner c;
  Real y = c.b;
end P;

// Result:
// broken/n_protected_access.mo:10:12: error[N006]: 'b' is protected in 'Inner'
//  10 |   Real y = c.b;
//     |            ^~~
// help: protected elements cannot be accessed with dot notation from outside their class (MLS 4.1)
// 1 error found
// exit: 1
// endResult
