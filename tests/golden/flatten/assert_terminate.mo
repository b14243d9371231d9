// vmtc: flatten -m AssertTerminate
// assert() with and without a level, terminate() inside a when-equation.
model AssertTerminate
  Real x = time;
equation
  assert(x < 10, "x too large");
  assert(x < 5, "x large", AssertionLevel.warning);
  when x > 8 then
    terminate("done");
  end when;
end AssertTerminate;

// Result:
// class AssertTerminate
//   Real x = time;
// equation
//   assert(x < 10, "x too large");
//   assert(x < 5, "x large", AssertionLevel.warning);
//   when x > 8 then
//     terminate("done");
//   end when;
// end AssertTerminate;
// exit: 0
// endResult
