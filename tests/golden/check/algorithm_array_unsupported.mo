// vmtc: check -m AlgorithmArray
// Counts: the section assigns elements of y, so all of y (MLS 11.1.2): 2 equations for the 2
// unknowns. Structural analysis computes algorithm sections of scalar variables only: U001 at the
// first assignment of the array.
model AlgorithmArray
  Real y[2];
algorithm
  y[1] := time;
  y[2] := 2 * y[1];
end AlgorithmArray;

// Result:
// model AlgorithmArray
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         yes
// check/algorithm_array_unsupported.mo:8:3: error[U001]: not supported: assigning the array 'y' (or its elements) in an algorithm section
//  8 |   y[1] := time;
//    |   ^~~~
// help: an algorithm section is one vector equation for the variables it assigns (MLS 11.1.2); vmtc computes those without when-statements, and when-statements at its top level, from scalar variables
// 1 error found
// exit: 1
// endResult
