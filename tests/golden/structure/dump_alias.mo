// vmtc: --dump=alias -m Aliases
// b = a, c = -a and d = 3 are aliases; a (differentiated) is kept.
model Aliases
  Real a(start = 1), b, c, d;
equation
  der(a) = -a + d;
  b = a;
  c = -b;
  d = 3;
end Aliases;

// Result:
// aliases of Aliases: 3 equations removed
//   b = a
//   c = -a
//   d = 3.0
// exit: 0
// endResult
