// vmtc: flatten -m Twice broken/input/duplicate_top.mo
// The same top-level class defined in two files on the command line.
model Twice
  Real x = 1;
end Twice;

// Result:
// broken/input/duplicate_top.mo:1:7: error[N002]: class 'Twice' is defined twice at the top level
//  1 | model Twice
//    |       ^~~~~
// help: rename one of them or load only one of the files
// 1 error found
// exit: 1
// endResult
