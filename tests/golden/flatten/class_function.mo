// vmtc: flatten -m ClassFunction
// A function called from an equation is flattened beside the model under its full name.
function twice
  input Real u;
  output Real y;
algorithm
  y := 2 * u;
end twice;

model ClassFunction
  Real x;
equation
  x = twice(time);
end ClassFunction;

// Result:
// function twice
//   input Real u;
//   output Real y;
// algorithm
//   y := 2 * u;
// end twice;
//
// class ClassFunction
//   Real x;
// equation
//   x = twice(time);
// end ClassFunction;
// exit: 0
// endResult
