// vmtc: flatten -m ComponentAsValue
// A structured component used where a value is needed.
model Sub
  Real speed;
end Sub;

model ComponentAsValue
  Sub s;
  Real y = s;
end ComponentAsValue;

// Result:
// broken/t_component_as_value.mo:9:12: error[T011]: 's' is a component of class 'Sub', not a value
//  9 |   Real y = s;
//    |            ^
// help: use one of its variables, e.g. s.speed
// 1 error found
// exit: 1
// endResult
