// vmtc: flatten -m IteratorSubscript
// A loop iterator is an Integer scalar and cannot be subscripted.
model IteratorSubscript
  Real x[3];
equation
  for i in 1:3 loop
    x[i] = i[1];
  end for;
end IteratorSubscript;

// Result:
// broken/t_loop_iterator_subscript.mo:7:12: error[T006]: loop iterator 'i' is an Integer and cannot be subscripted
//  7 |     x[i] = i[1];
//    |            ^~~~
// 1 error found
// exit: 1
// endResult
