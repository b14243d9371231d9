// vmtc: flatten -m IO2
// An inner declared in a base class serves the outer components of a component array.
model World
  parameter Real g = 9.81;
  Real t = time;
end World;
model Body
  outer World world;
  Real f = world.g;
end Body;
model Base
  inner World world(g = 3);
end Base;
model IO2
  extends Base;
  Body b[2];
end IO2;

// Result:
// class IO2
//   parameter Real world.g = 3;
//   Real world.t = time;
//   Real b[1].f = world.g;
//   Real b[2].f = world.g;
// end IO2;
// exit: 0
// endResult
