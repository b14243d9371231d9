// vmtc: --dump=cpp -m StringVariable
// String variables pass structural analysis (check/string_variable) but are not simulated.
model StringVariable
  String label = "a";
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
end StringVariable;

// Result:
// codegen/string_variable.mo:4:10: error[U002]: not supported by code generation yet: the String variable 'label' (Strings are supported as arguments of external object constructors only)
//  4 |   String label = "a";
//    |          ^~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
