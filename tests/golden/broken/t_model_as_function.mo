// vmtc: flatten -m ModelAsFunction
// Calling a model as if it were a function.
model Plant
  Real x;
end Plant;

model ModelAsFunction
  Real y = Plant(time);
end ModelAsFunction;

// Result:
// broken/t_model_as_function.mo:8:12: error[T015]: 'Plant' is a model, not a function
//  8 |   Real y = Plant(time);
//    |            ^~~~~~~~~~~
// 1 error found
// exit: 1
// endResult
