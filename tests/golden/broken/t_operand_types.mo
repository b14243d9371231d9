// vmtc: flatten -m D
// MLS 3.4/3.5: and/or need Boolean operands, arithmetic needs numbers.
model D
  Real x = time;
  Boolean b = x and true;
  Real y = x + true;
  Real z = if x then 1 else 2;
end D;

// Result:
// broken/t_operand_types.mo:5:15: error[T023]: 'and'/'or' need Boolean operands, not Real
//  5 |   Boolean b = x and true;
//    |               ^~~~~~~~~~
// help: compare numbers with a relation first, e.g. x > 0
// broken/t_operand_types.mo:6:12: error[T023]: arithmetic needs numbers, not Boolean
//  6 |   Real y = x + true;
//    |            ^~~~~~~~
// help: Boolean and String values cannot be used in arithmetic (MLS 3.4)
// broken/t_operand_types.mo:7:15: error[T023]: the condition of an if-expression must be Boolean, not Real
//  7 |   Real z = if x then 1 else 2;
//    |               ^
// help: write a relation such as x > 0
// 3 errors found
// exit: 1
// endResult
