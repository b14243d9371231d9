// vmtc: flatten -m Redeclare
// 'redeclare' is outside the supported subset (U001).
model Base
  Real x = 1;
end Base;

model Redeclare
  extends Base(redeclare Real x = 2);
end Redeclare;

// Result:
// broken/u_redeclare.mo:8:16: error[U001]: not supported: redeclare
//  8 |   extends Base(redeclare Real x = 2);
//    |                ^~~~~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
