// vmtc: flatten -m Outer
// Protected elements are accessible and modifiable in a class that extends their class (MLS 4.1,
// 7.2): extends Inner(b = 3) and y = b are allowed; d.b stays protected in the flat model.
model Inner
  Real a = 1;
protected
  Real b = 2;
end Inner;
model D
  extends Inner(b = 3);
  Real y = b;
end D;
model Outer
  D d;
end Outer;

// Result:
// class Outer
//   Real d.a = 1;
//   Real d.y = d.b;
// protected
//   Real d.b = 3;
// end Outer;
// exit: 0
// endResult
