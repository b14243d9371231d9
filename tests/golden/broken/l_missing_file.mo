// vmtc: flatten -m A broken/input/does_not_exist.mo
// A source file on the command line that does not exist.
model A
  Real x = 1;
end A;

// Result:
// vmtc: error[L001]: cannot read file 'broken/input/does_not_exist.mo'
// help: check the path and its permissions
// 1 error found
// exit: 1
// endResult
