// vmtc: flatten -m NestedModification
// Nested modifications a(b(c = 1)) reach two levels down; a dotted name a.b.d = 2 is the same as
// a(b(d = 2)); attribute modifications go on the leaf (MLS 7.2).
model C
  parameter Real c = 0;
  parameter Real d = 0;
  Real x(start = 0);
equation
  der(x) = c + d;
end C;

model B
  C b;
end B;

model NestedModification
  B a(b(c = 1, x(start = 5)), b.d = 2);
end NestedModification;

// Result:
// class NestedModification
//   parameter Real a.b.c = 1;
//   parameter Real a.b.d = 2;
//   Real a.b.x(start = 5);
// equation
//   der(a.b.x) = a.b.c + a.b.d;
// end NestedModification;
// exit: 0
// endResult
