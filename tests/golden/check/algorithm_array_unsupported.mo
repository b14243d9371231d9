// vmtc: check -m AlgorithmWholeArray
// Counts: the section assigns y, so all of y (MLS 11.1.2): 2 equations for the 2 unknowns.
// Structural analysis computes the elements of assigned arrays, one output each, but not an
// assignment of the whole array: U001 at the assigned array.
model AlgorithmWholeArray
  Real y[2];
algorithm
  y := {1, 2} * time;
end AlgorithmWholeArray;

// Result:
// model AlgorithmWholeArray
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         yes
// check/algorithm_array_unsupported.mo:8:3: error[U001]: not supported: 'y' of an array that the algorithm section assigns (only its elements, with subscripts known before simulation: literals or for-iterators over literal ranges)
//  8 |   y := {1, 2} * time;
//    |   ^
// help: an algorithm section is one vector equation for the variables it assigns (MLS 11.1.2); vmtc computes those without when-statements, and when-statements at its top level, from scalar variables
// 1 error found
// exit: 1
// endResult
