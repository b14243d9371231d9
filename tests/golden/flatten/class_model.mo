// vmtc: flatten -m ClassModel
// A model with a parameter, a state and an output; description strings stay on the flat model.
model ClassModel "first-order decay"
  parameter Real k = 2.5 "rate";
  Real x(start = 1.0);
  output Real y "observed";
equation
  der(x) = -k * x;
  y = 2 * x;
end ClassModel;

// Result:
// class ClassModel "first-order decay"
//   parameter Real k = 2.5 "rate";
//   Real x(start = 1.0);
//   output Real y "observed";
// equation
//   der(x) = -k * x;
//   y = 2 * x;
// end ClassModel;
// exit: 0
// endResult
