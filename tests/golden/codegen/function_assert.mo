// vmtc: --dump=cpp -m FunctionAssert
// Statements other than assignments, if, for, while, break and return are not generated in
// functions yet (here an assert).
model FunctionAssert
  function checked
    input Real u;
    output Real y;
  algorithm
    assert(u > -1, "u must exceed -1");
    y := u;
  end checked;
  Real x(start = 0, fixed = true);
equation
  der(x) = checked(-x);
end FunctionAssert;

// Result:
// codegen/function_assert.mo:14:3: error[U002]: not supported by code generation yet: this statement in function 'FunctionAssert.checked' (a call)
//  14 |   der(x) = checked(-x);
//     |   ^~~~~~~~~~~~~~~~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
