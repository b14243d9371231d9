// vmtc: flatten -m EnumerationAsNumber
// Enumeration literals used as numbers (MLS 4.9.5: an enumeration value converts to Integer only
// with Integer(); arithmetic needs numbers, MLS 10.6).
type Mode = enumeration(slow, fast);
model EnumerationAsNumber
  parameter Integer i = Mode.fast;
  Real x = Mode.slow + 1;
  parameter Integer j = Integer(Mode.fast);
end EnumerationAsNumber;

// Result:
// broken/t_enumeration_as_number.mo:7:12: error[T023]: arithmetic needs numbers, not an enumeration
//  7 |   Real x = Mode.slow + 1;
//    |            ^~~~~~~~~~~~~
// help: Boolean and String values cannot be used in arithmetic (MLS 3.4)
// broken/t_enumeration_as_number.mo:6:25: error[T020]: 'i' is Integer but is given a value of type an enumeration
//  6 |   parameter Integer i = Mode.fast;
//    |                         ^~~~~~~~~
// help: give it a value of its own type (MLS 10.6.13 allows Integer where Real is expected, not the reverse)
// 2 errors found
// exit: 1
// endResult
