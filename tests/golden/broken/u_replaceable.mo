// vmtc: flatten -m Replaceable
// 'replaceable' is outside the supported subset (U001).
model Replaceable
  replaceable Real x = 1;
end Replaceable;

// Result:
// broken/u_replaceable.mo:4:3: error[U001]: not supported: replaceable
//  4 |   replaceable Real x = 1;
//    |   ^~~~~~~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
