// vmtc: flatten -m OuterModified
// An outer element cannot be modified, not even its elements (MLS 5.4).
model World
  parameter Real g = 9.81;
end World;

model Body
  outer World world(g = 1);
end Body;

model OuterModified
  inner World world;
  Body b;
end OuterModified;

// Result:
// broken/m_outer_modified.mo:8:20: error[M004]: an 'outer' element cannot be modified
//  8 |   outer World world(g = 1);
//    |                    ^~~~~~~
// help: modify the 'inner' declaration instead (MLS 5.4)
// 1 error found
// exit: 1
// endResult
