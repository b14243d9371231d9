// vmtc: --dump=cpp -m StringParameter
// A String parameter has a value in code generation only as an external object constructor's
// argument: a comparison in an equation is not generated (it would compare placeholders).
model StringParameter
  parameter String mode = "fast";
  Real k = if mode == "fast" then 2 else 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k * x;
end StringParameter;

// Result:
// codegen/string_parameter.mo:9:3: error[U002]: not supported by code generation yet: the String parameter 'mode' in an expression (Strings are supported as arguments of external object constructors only)
//  9 |   der(x) = -k * x;
//    |   ^~~~~~~~~~~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
