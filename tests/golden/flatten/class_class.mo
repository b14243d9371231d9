// vmtc: flatten -m ClassClass
// The generic restriction 'class' can be used as a model.
class Base
  Real a = 1;
end Base;

class ClassClass
  Base b;
  Real c = b.a + 1;
end ClassClass;

// Result:
// class ClassClass
//   Real b.a = 1;
//   Real c = b.a + 1;
// end ClassClass;
// exit: 0
// endResult
