// vmtc: flatten -m UndefinedName
// A misspelled variable name, with a did-you-mean suggestion.
model UndefinedName
  parameter Real length = 2;
  Real l = lenght;
end UndefinedName;

// Result:
// broken/n_undefined_name.mo:5:12: error[N001]: undefined name 'lenght'
//  5 |   Real l = lenght;
//    |            ^~~~~~
// help: did you mean 'length'?
// 1 error found
// exit: 1
// endResult
