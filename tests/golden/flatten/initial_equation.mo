// vmtc: flatten -m InitialEquation
// An initial equation section goes to the flat model's initial equations.
model InitialEquation
  Real x;
  Real y;
initial equation
  x = 1;
  der(y) = 0;
equation
  der(x) = -x;
  der(y) = x - y;
end InitialEquation;

// Result:
// class InitialEquation
//   Real x;
//   Real y;
// initial equation
//   x = 1;
//   der(y) = 0;
// equation
//   der(x) = -x;
//   der(y) = x - y;
// end InitialEquation;
// exit: 0
// endResult
