// vmtc: check -m AlgorithmReadOrder
// y reads n before the when-statement of the same section assigns it: in the section that is the
// value n starts from, pre(n) (MLS 11.1.2). vmtc computes the when-statement apart from the
// statements around it, which is exact only when no statement reads what a later part assigns:
// U001 at the read. Counts: n and y, 2 equations from the section.
model AlgorithmReadOrder
  discrete Integer n(start = 0);
  Real y;
algorithm
  y := n * time;
  when sample(0, 1) then
    n := pre(n) + 1;
  end when;
end AlgorithmReadOrder;

// Result:
// model AlgorithmReadOrder
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        2 (0 initial)
//   balanced:         yes
// check/algorithm_read_order_unsupported.mo:10:8: error[U001]: not supported: 'n' is read here before the statement at line 11 assigns it (a when-statement and the statements around it are computed separately)
//  10 |   y := n * time;
//     |        ^
// help: an algorithm section is one vector equation for the variables it assigns (MLS 11.1.2); vmtc computes those without when-statements, and when-statements at its top level, from scalar variables
// 1 error found
// exit: 1
// endResult
