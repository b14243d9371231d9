// vmtc: flatten -m ComponentArrayMod
// A non-each modification of a component array needs one value per element (MLS 7.2.5).
model Cell
  parameter Real k = 1;
end Cell;

model ComponentArrayMod
  Cell c[3](k = {1, 2});
end ComponentArrayMod;

// Result:
// broken/t_component_array_mod.mo:8:17: error[T001]: modification has 2 elements but the component array has 3
//  8 |   Cell c[3](k = {1, 2});
//    |                 ^~~~~~
// help: give one value per array element, or use 'each'
// 1 error found
// exit: 1
// endResult
