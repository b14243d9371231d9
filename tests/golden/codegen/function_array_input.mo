// vmtc: --dump=cpp -m FunctionArrayInput
// Array arguments of functions are not lowered to the scalar DAE yet (U001).
model FunctionArrayInput
  function total
    input Real u[2];
    output Real y;
  algorithm
    y := u[1] + u[2];
  end total;
  Real x(start = 0, fixed = true);
equation
  der(x) = total({1, x});
end FunctionArrayInput;

// Result:
// codegen/function_array_input.mo:12:18: error[U001]: not supported: array arguments to 'FunctionArrayInput.total' in equations
//  12 |   der(x) = total({1, x});
//     |                  ^~~~~~
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
