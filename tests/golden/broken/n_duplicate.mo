// vmtc: flatten -m Duplicate
// Two declarations of the same name (MLS 4.5).
model Duplicate
  Real x;
  parameter Real x = 2;
equation
  x = 1;
end Duplicate;

// Result:
// broken/n_duplicate.mo:5:18: error[N002]: 'x' is declared twice
//  5 |   parameter Real x = 2;
//    |                  ^
// help: the other declaration is at 4:8; rename one of them
// 1 error found
// exit: 1
// endResult
