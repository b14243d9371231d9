// vmtc: flatten -m ComponentArray
// An array of model components gives one set of variables per element (MLS 10.1); a non-each
// modification with an array value is split by index, an each-modification is given to all.
model Cell
  parameter Real k = 1;
  parameter Real t = 0;
  Real x;
equation
  x = k * time + t;
end Cell;

model ComponentArray
  Cell c[3](k = {1, 2, 3}, each t = 0.5);
end ComponentArray;

// Result:
// class ComponentArray
//   parameter Real c[1].k = 1;
//   parameter Real c[1].t = 0.5;
//   Real c[1].x;
//   parameter Real c[2].k = 2;
//   parameter Real c[2].t = 0.5;
//   Real c[2].x;
//   parameter Real c[3].k = 3;
//   parameter Real c[3].t = 0.5;
//   Real c[3].x;
// equation
//   c[1].x = c[1].k * time + c[1].t;
//   c[2].x = c[2].k * time + c[2].t;
//   c[3].x = c[3].k * time + c[3].t;
// end ComponentArray;
// exit: 0
// endResult
