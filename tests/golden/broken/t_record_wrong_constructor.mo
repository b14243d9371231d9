// vmtc: flatten -m WrongConstructor
// A record declaration equation with the constructor of another record.
record A
  Real x = 1;
end A;

record B
  Real x = 2;
end B;

model WrongConstructor
  A a = B(x = 3);
end WrongConstructor;

// Result:
// broken/t_record_wrong_constructor.mo:12:9: error[T013]: record 'A' cannot be given a value of 'B'
//  12 |   A a = B(x = 3);
//     |         ^~~~~~~~
// help: use the record constructor A(...)
// 1 error found
// exit: 1
// endResult
