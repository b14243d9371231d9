// vmtc: flatten -m FunctionPublic
// A public function component that is neither input nor output (MLS 12.2).
function f
  input Real u;
  output Real y;
  Real tmp;
algorithm
  tmp := u;
  y := tmp;
end f;

model FunctionPublic
  Real y = f(time);
end FunctionPublic;

// Result:
// broken/t_function_public_component.mo:6:8: error[T014]: public function component 'tmp' must be input or output
//  6 |   Real tmp;
//    |        ^~~
// help: declare it 'input' or 'output', or move it to a protected section (MLS 12.2)
// 1 error found
// exit: 1
// endResult
