// vmtc: check -m TupleArrayOutput
// An equation with several outputs of a function call takes scalar outputs only: the array
// output v is refused with its location.
model TupleArrayOutput
  function split
    input Real t;
    output Real s;
    output Real v[2];
  algorithm
    s := t;
    v := {t, 2 * t};
  end split;
  Real s, v[2];
equation
  (s, v) = split(time);
end TupleArrayOutput;

// Result:
// model TupleArrayOutput
//   variables:        3 scalars (3 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 0
//   equations:        3 (0 initial)
//   balanced:         yes
// structure/tuple_array_output.mo:15:7: error[U001]: not supported: an array output of a function call
//  15 |   (s, v) = split(time);
//     |       ^
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
