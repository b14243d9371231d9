// vmtc: flatten -m C
// Conditions of if- and when-equations and of assert must be Boolean; all three are reported.
model C
  Real x = time;
  Real y;
  Real z;
equation
  if x then
    y = 1;
  else
    y = 2;
  end if;
  when x then
    z = 1;
  end when;
  assert(x, "m");
end C;

// Result:
// broken/t_condition_types.mo:8:6: error[T020]: the condition of an if-equation must be Boolean, not Real
//  8 |   if x then
//    |      ^
// help: write a relation such as x > 0
// broken/t_condition_types.mo:13:8: error[T020]: the condition of a when-equation must be Boolean, not Real
//  13 |   when x then
//     |        ^
// help: write a relation such as x > 0
// broken/t_condition_types.mo:16:10: error[T020]: the condition of assert must be Boolean, not Real
//  16 |   assert(x, "m");
//     |          ^
// help: write a relation such as x > 0
// 3 errors found
// exit: 1
// endResult
