// vmtc: flatten -m Loop
// A class that extends itself.
model Loop
  extends Loop;
end Loop;

// Result:
// broken/i_extends_itself.mo:3:7: error[I001]: class 'Loop' extends itself
//  3 | model Loop
//    |       ^~~~
// 1 error found
// exit: 1
// endResult
