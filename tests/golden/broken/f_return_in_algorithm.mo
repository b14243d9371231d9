// vmtc: flatten -m ReturnInAlgorithm
// A return-statement in an algorithm section of a model (MLS 11.2.4: only inside functions).
model ReturnInAlgorithm
  Real y;
algorithm
  y := time;
  return;
end ReturnInAlgorithm;

// Result:
// broken/f_return_in_algorithm.mo:7:3: error[F019]: a return-statement is allowed only in a function
//  7 |   return;
//    |   ^~~~~~
// help: an algorithm section of a model runs to its end (MLS 11.2.4, 12.1.2); use if-statements instead
// 1 error found
// exit: 1
// endResult
