// vmtc: flatten -m BindingCycle
// Parameter bindings that depend on each other, not used as a dimension (MLS 4.5: parameters are
// computed from their bindings before simulation, which needs an order without cycles).
model BindingCycle
  parameter Real a = b + 1;
  parameter Real b = 2 * a;
  Real x = a * time;
end BindingCycle;

// Result:
// broken/i_parameter_binding_cycle.mo:5:22: error[I002]: the value of 'a' depends on itself: a -> b -> a
//  5 |   parameter Real a = b + 1;
//    |                      ^~~~~
// help: break the cycle of declaration equations
// 1 error found
// exit: 1
// endResult
