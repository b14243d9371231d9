// vmtc: check -m AlgorithmReadBetween
// The when-statement reads z between the two statements outside it that assign z: in the section
// it reads 1, the value in between. vmtc computes the when-statement apart from the statements
// around it (which give z its final value 2), so it cannot give that value: U001 at the read.
// Counts: n, y, z, 3 equations from the section (MLS 11.1.2).
model AlgorithmReadBetween
  discrete Integer n(start = 0);
  discrete Real y;
  Real z;
algorithm
  z := 1;
  when sample(0, 1) then
    n := pre(n) + 1;
    y := z;
  end when;
  z := 2;
end AlgorithmReadBetween;

// Result:
// model AlgorithmReadBetween
//   variables:        3 scalars (3 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        3 (0 initial)
//   balanced:         yes
// check/algorithm_read_order_unsupported.mo:14:10: error[U001]: not supported: 'z' is read here between the statements at lines 11 and 16 that assign it (a when-statement and the statements around it are computed separately)
//  14 |     y := z;
//     |          ^
// help: an algorithm section is one vector equation for the variables it assigns (MLS 11.1.2); vmtc computes those without when-statements, and when-statements at its top level, from scalar variables
// 1 error found
// exit: 1
// endResult
