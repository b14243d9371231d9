// vmtc: flatten -m Derived
// A local declaration identical to an inherited one is the same element, kept once (MLS 7.1:
// only declarations that are not identical are an error, broken/n_duplicate_inherited_different).
model Base
  parameter Real a = 1;
  Real x;
end Base;
model Derived
  extends Base;
  Real x;
  parameter Real a = 1;
equation
  x = a;
end Derived;

// Result:
// class Derived
//   parameter Real a = 1;
//   Real x;
// equation
//   x = a;
// end Derived;
// exit: 0
// endResult
