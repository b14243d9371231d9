// vmtc: flatten -m Top
// An inner whose class extends the class of the outer (a subtype, MLS 5.4): the outer sees the
// elements it declares.
model World
  parameter Real g = 9.81;
end World;
model DetailedWorld
  extends World;
  parameter Real rho = 1.2;
end DetailedWorld;
model Body
  outer World world;
  Real f = world.g;
end Body;
model Top
  inner DetailedWorld world;
  Body b;
end Top;

// Result:
// class Top
//   parameter Real world.g = 9.81;
//   parameter Real world.rho = 1.2;
//   Real b.f = world.g;
// end Top;
// exit: 0
// endResult
