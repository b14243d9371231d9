// vmtc: flatten -m FinalModification
// A final modification (c(final b = 5)) makes the element final in the flat model, like a final
// declaration (MLS 7.2.6).
model Base
  final parameter Real a = 1;
  parameter Real b = 2;
end Base;

model FinalModification
  Base c(final b = 5);
end FinalModification;

// Result:
// class FinalModification
//   final parameter Real c.a = 1;
//   final parameter Real c.b = 5;
// end FinalModification;
// exit: 0
// endResult
