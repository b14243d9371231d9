// vmtc: flatten -m Expandable
// Expandable connectors are outside the supported subset (U001).
expandable connector Bus
end Bus;

model Expandable
  Bus bus;
end Expandable;

// Result:
// broken/u_expandable.mo:3:1: error[U001]: not supported: expandable connector
//  3 | expandable connector Bus
//    | ^~~~~~~~~~~~~~~~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
