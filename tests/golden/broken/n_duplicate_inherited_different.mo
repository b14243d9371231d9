// vmtc: flatten -m Derived
// A local declaration of an inherited name that differs from the inherited one (another start
// value, another variability) is a duplicate (MLS 7.1; identical ones are one element,
// flatten/identical_inherited_declaration).
model Base
  parameter Real a = 1;
  Real x;
end Base;
model Derived
  extends Base;
  Real x(start = 2);
  constant Real a = 1;
equation
  x = a;
end Derived;

// Result:
// broken/n_duplicate_inherited_different.mo:11:8: error[N002]: 'x' is declared twice
//  11 |   Real x(start = 2);
//     |        ^
// help: the other declaration is at 7:8; rename one of them
// broken/n_duplicate_inherited_different.mo:12:17: error[N002]: 'a' is declared twice
//  12 |   constant Real a = 1;
//     |                 ^
// help: the other declaration is at 6:18; rename one of them
// 2 errors found
// exit: 1
// endResult
