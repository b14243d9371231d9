// vmtc: flatten -m CallPartial
// A call of a partial function (MLS 12.1: a partial function cannot be called).
partial function Interface
  input Real x;
  output Real y;
end Interface;
model CallPartial
  Real y = Interface(time);
end CallPartial;

// Result:
// broken/i_partial_function_call.mo:8:12: error[I003]: function 'Interface' is partial and cannot be called
//  8 |   Real y = Interface(time);
//    |            ^~~~~~~~~~~~~~~
// help: call a non-partial function that extends it (MLS 12.1)
// 1 error found
// exit: 1
// endResult
