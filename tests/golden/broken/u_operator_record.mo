// vmtc: flatten -m OperatorRecord
// Operator records are outside the supported subset (U001).
operator record Complex
  Real re;
  Real im;
end Complex;

model OperatorRecord
  Complex c;
end OperatorRecord;

// Result:
// broken/u_operator_record.mo:3:1: error[U001]: not supported: operator record
//  3 | operator record Complex
//    | ^~~~~~~~~~~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
