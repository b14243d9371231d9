// vmtc: flatten -m Incompatible
// Connectors with different components cannot be connected (MLS 9.3).
connector Pin
  Real v;
  flow Real i;
end Pin;

connector Flange
  Real phi;
  flow Real tau;
end Flange;

model A
  Pin p;
end A;

model B
  Flange f;
end B;

model Incompatible
  A a;
  B b;
equation
  connect(a.p, b.f);
end Incompatible;

// Result:
// broken/c_incompatible.mo:25:3: error[C001]: incompatible connectors in connect(a.p, b.f): {i, v} vs {phi, tau}
//  25 |   connect(a.p, b.f);
//     |   ^~~~~~~~~~~~~~~~~
// help: connected connectors need the same components (MLS 9.3)
// 1 error found
// exit: 1
// endResult
