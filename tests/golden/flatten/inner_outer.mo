// vmtc: flatten -m InnerOuter
// An 'outer' component refers to the 'inner' one of an enclosing instance (MLS 5.4): both
// sub-models use world.g, and no variable is created for the outer declarations.
model World
  parameter Real g = 9.81;
end World;

model Body
  outer World world;
  Real a;
equation
  a = -world.g;
end Body;

model Assembly
  Body b;
end Assembly;

model InnerOuter
  inner World world(g = 1.62);
  Body b1;
  Assembly asm;
end InnerOuter;

// Result:
// class InnerOuter
//   parameter Real world.g = 1.62;
//   Real b1.a;
//   Real asm.b.a;
// equation
//   b1.a = -world.g;
//   asm.b.a = -world.g;
// end InnerOuter;
// exit: 0
// endResult
