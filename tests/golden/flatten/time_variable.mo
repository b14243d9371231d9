// vmtc: flatten -m TimeVariable
// The built-in variable 'time' in equations and bindings; der of an expression.
model TimeVariable
  Real x(start = 0);
  Real y = time ^ 2;
equation
  der(x) = sin(time);
end TimeVariable;

// Result:
// class TimeVariable
//   Real x(start = 0);
//   Real y = time ^ 2;
// equation
//   der(x) = sin(time);
// end TimeVariable;
// exit: 0
// endResult
