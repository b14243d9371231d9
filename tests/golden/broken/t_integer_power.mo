// vmtc: flatten -m IntegerPower
// Exponentiation is Real even for Integer operands (MLS 10.6.7), so it cannot bind an Integer.
model IntegerPower
  parameter Integer a = 5;
  Integer n = a ^ 2;
end IntegerPower;

// Result:
// broken/t_integer_power.mo:5:15: error[T020]: 'n' is Integer but is given a value of type Real
//  5 |   Integer n = a ^ 2;
//    |               ^~~~~
// help: give it a value of its own type (MLS 10.6.13 allows Integer where Real is expected, not the reverse)
// 1 error found
// exit: 1
// endResult
