// vmtc: flatten
// A command line without -m is a usage error: exit code 2, not 1.
model M
  Real x = 1;
end M;

// Result:
// --model is required
// Run with --help for more information.
// exit: 2
// endResult
