// vmtc: flatten -m StringBuiltins
// String concatenation with '+' and the String() conversion in an assert message.
model StringBuiltins
  parameter String name = "axis";
  Real x = time;
equation
  assert(x < 100, name + " position " + String(x) + " too large");
end StringBuiltins;

// Result:
// class StringBuiltins
//   parameter String name = "axis";
//   Real x = time;
// equation
//   assert(x < 100, name + " position " + String(x) + " too large");
// end StringBuiltins;
// exit: 0
// endResult
