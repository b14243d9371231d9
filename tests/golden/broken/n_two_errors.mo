// vmtc: flatten -m TwoErrors
// Errors in two different equations are both reported (the sink continues after an error).
model TwoErrors
  Real x;
  Real y;
equation
  x = undefinedA;
  y = undefinedB;
end TwoErrors;

// Result:
// broken/n_two_errors.mo:7:7: error[N001]: undefined name 'undefinedA'
//  7 |   x = undefinedA;
//    |       ^~~~~~~~~~
// help: declare it, or check the spelling
// broken/n_two_errors.mo:8:7: error[N001]: undefined name 'undefinedB'
//  8 |   y = undefinedB;
//    |       ^~~~~~~~~~
// help: declare it, or check the spelling
// 2 errors found
// exit: 1
// endResult
