// vmtc: flatten -m FinalModification
// A 'final' declaration is marked final in the flat model and keeps its value; a non-final
// sibling is modified as usual.
model Base
  final parameter Real a = 1;
  parameter Real b = 2;
end Base;

model FinalModification
  Base c(b = 5);
  Real x(final start = 2) = time;
end FinalModification;

// Result:
// class FinalModification
//   final parameter Real c.a = 1;
//   parameter Real c.b = 5;
//   Real x(final start = 2) = time;
// end FinalModification;
// exit: 0
// endResult
