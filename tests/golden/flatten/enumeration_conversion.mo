// vmtc: flatten -m En
// Integer() and String() of an enumeration value and ordering comparisons of literals
// (MLS 4.9.5.2).
type Mode = enumeration(a, b, c);
model En
  parameter Mode m = Mode.b;
  Integer k = Integer(m);
  Boolean g = m > Mode.a;
  String s = String(m);
end En;

// Result:
// type Mode = enumeration(a, b, c);
//
// class En
//   parameter Mode m = Mode.b;
//   Integer k = Integer(m);
//   Boolean g = m > Mode.a;
//   String s = String(m);
// end En;
// exit: 0
// endResult
