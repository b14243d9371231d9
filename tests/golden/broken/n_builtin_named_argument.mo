// vmtc: flatten -m BuiltinNamedArgument
// A misspelt named argument of a built-in (MLS 3.7.5: sample has the inputs start and interval).
model BuiltinNamedArgument
  discrete Real c(start = 0, fixed = true);
equation
  when sample(strt = 0, interval = 0.1) then
    c = pre(c) + 1;
  end when;
end BuiltinNamedArgument;

// Result:
// broken/n_builtin_named_argument.mo:6:15: error[N003]: 'sample' has no input named 'strt'
//  6 |   when sample(strt = 0, interval = 0.1) then
//    |               ^~~~~~~~
// help: did you mean 'start'?
// 1 error found
// exit: 1
// endResult
