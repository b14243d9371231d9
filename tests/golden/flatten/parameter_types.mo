// vmtc: flatten -m ParameterTypes
// Boolean, Integer and String parameters, and a Boolean parameter in an if-expression.
model ParameterTypes
  parameter Boolean on = true;
  parameter Integer n = 4;
  parameter String name = "axis \"X\"";
  Real y = if on then n else 0;
end ParameterTypes;

// Result:
// class ParameterTypes
//   parameter Boolean on = true;
//   parameter Integer n = 4;
//   parameter String name = "axis \"X\"";
//   Real y = if on then n else 0;
// end ParameterTypes;
// exit: 0
// endResult
