// vmtc: --dump=cpp -m ExternalStringInput
// Strings are supported as constructor arguments only: an external function with a String input
// called in an equation is not generated.
model ExternalStringInput
  function report
    input String label;
    input Real u;
    output Real y;
  external "C" y = reportValue(label, u);
  end report;
  Real y = report("y", time);
end ExternalStringInput;

// Result:
// codegen/external_object_string_input.mo:11:8: error[U002]: not supported by code generation yet: the String input 'label' of function 'ExternalStringInput.report' in an equation (Strings are supported as arguments of external object constructors only)
//  11 |   Real y = report("y", time);
//     |        ^
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
