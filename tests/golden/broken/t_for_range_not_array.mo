// vmtc: flatten -m RangeNotArray
// A for-equation whose range is a scalar.
model RangeNotArray
  Real x[3];
equation
  for i in 3 loop
    x[i] = i;
  end for;
end RangeNotArray;

// Result:
// broken/t_for_range_not_array.mo:6:12: error[T018]: the range of for-loop iterator 'i' is not an array
//  6 |   for i in 3 loop
//    |            ^
// 1 error found
// exit: 1
// endResult
