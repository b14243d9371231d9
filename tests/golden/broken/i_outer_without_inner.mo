// vmtc: flatten -m OuterWithoutInner
// An 'outer' element needs a matching 'inner' one in an enclosing instance (MLS 5.4).
model World
  parameter Real g = 9.81;
end World;

model Body
  outer World world;
  Real a = world.g;
end Body;

model OuterWithoutInner
  Body b;
end OuterWithoutInner;

// Result:
// broken/i_outer_without_inner.mo:8:15: error[I004]: no 'inner World world' in an enclosing instance
//  8 |   outer World world;
//    |               ^~~~~
// help: declare 'inner World world' in the model that contains this component
// 1 error found
// exit: 1
// endResult
