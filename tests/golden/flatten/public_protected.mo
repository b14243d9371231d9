// vmtc: flatten -m PublicProtected
// Protected elements are flattened as protected variables; a protected section in a component's
// class makes its variables protected too (MLS 4.1); the printer lists them in a protected section.
model Inner
  Real a = 1;
protected
  Real b = 2;
end Inner;

model PublicProtected
  Real x = 1;
  Inner c;
protected
  parameter Real k = 2;
  Real z = k * x;
public
  Real w = z;
end PublicProtected;

// Result:
// class PublicProtected
//   Real x = 1;
//   Real c.a = 1;
//   Real w = z;
// protected
//   Real c.b = 2;
//   parameter Real k = 2;
//   Real z = k * x;
// end PublicProtected;
// exit: 0
// endResult
