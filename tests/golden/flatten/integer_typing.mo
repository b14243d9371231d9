// vmtc: flatten -m TJ
// Integer-valued built-ins keep an Integer type (div, integer, mod, rem, abs, sign, max, min, sum,
// size), Integer is accepted where Real is expected, and relations of Integer and Real are
// Boolean (MLS 10.6.13); none of these is a type error.
model TJ
  parameter Integer a = 5;
  Integer n = div(a, 2) + integer(2.5);
  Real r = a;
  Boolean b = a > 2.5;
  Integer m = if b then 1 else 2;
  Integer i = mod(7, 3) + rem(7, 3) + abs(-2) + sign(-3) + max(1, 2) + min(3, 4) + sum({1, 2}) + size({1}, 1);
end TJ;

// Result:
// class TJ
//   parameter Integer a = 5;
//   Integer n = div(a, 2) + integer(2.5);
//   Real r = a;
//   Boolean b = a > 2.5;
//   Integer m = if b then 1 else 2;
//   Integer i = mod(7, 3) + rem(7, 3) + abs(-2) + sign(-3) + max(1, 2) + min(3, 4) + sum({1, 2}) + size({1}, 1);
// end TJ;
// exit: 0
// endResult
