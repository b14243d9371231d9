// vmtc: flatten -m ModelAlgorithm
// Algorithm and initial algorithm sections of a model, with a when-statement (MLS 11.2.7).
model ModelAlgorithm
  Real x;
  discrete Real count(start = 0);
  Real y;
initial algorithm
  y := 0;
algorithm
  x := sin(time);
  when x > 0.5 then
    count := pre(count) + 1;
  elsewhen x < -0.5 then
    count := pre(count) - 1;
  end when;
equation
  der(y) = x;
end ModelAlgorithm;

// Result:
// class ModelAlgorithm
//   Real x;
//   discrete Real count(start = 0);
//   Real y;
// initial algorithm
//   y := 0;
// equation
//   der(y) = x;
// algorithm
//   x := sin(time);
//   when x > 0.5 then
//     count := pre(count) + 1;
//   elsewhen x < -0.5 then
//     count := pre(count) - 1;
//   end when;
// end ModelAlgorithm;
// exit: 0
// endResult
