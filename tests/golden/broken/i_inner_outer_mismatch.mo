// vmtc: flatten -m Top
// An outer whose inner has a class without the outer's elements (MLS 5.4: the inner component
// must be a subtype of the outer one).
model World
  parameter Real g = 9.81;
end World;
model Other
  parameter Real h = 1;
end Other;
model Body
  outer World world;
  Real f = world.g;
end Body;
model Top
  inner Other world;
  Body b;
end Top;

// Result:
// broken/i_inner_outer_mismatch.mo:11:9: error[I013]: 'outer World world' does not match 'inner Other world': the inner lacks 'g' of the outer
//  11 |   outer World world;
//     |         ^~~~~
// help: the inner component must be a subtype of the outer one (MLS 5.4); give both the same class
// 1 error found
// exit: 1
// endResult
