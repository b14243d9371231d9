// vmtc: flatten -m AssertArguments
// assert() with a message that is not a String and an Integer level (MLS 8.3.7: the message is a
// String, the level an AssertionLevel).
model AssertArguments
  Real x = time;
equation
  assert(x < 10, x);
  assert(x < 20, "too large", 1);
end AssertArguments;

// Result:
// broken/t_assert_arguments.mo:7:18: error[T020]: the message of assert must be a String, not Real
//  7 |   assert(x < 10, x);
//    |                  ^
// help: write the message as a String, e.g. "x must be positive" (MLS 8.3.7)
// broken/t_assert_arguments.mo:8:31: error[T020]: the level of assert must be AssertionLevel.error or AssertionLevel.warning, not Integer
//  8 |   assert(x < 20, "too large", 1);
//    |                               ^
// help: write AssertionLevel.warning or AssertionLevel.error (MLS 8.3.7)
// 2 errors found
// exit: 1
// endResult
