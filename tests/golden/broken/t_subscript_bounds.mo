// vmtc: flatten -m SubscriptBounds
// A constant subscript outside the dimension of a component array (MLS 10.5).
model Cell
  Real x;
end Cell;

model SubscriptBounds
  Cell c[2];
  Real y = c[3].x;
end SubscriptBounds;

// Result:
// broken/t_subscript_bounds.mo:9:14: error[T005]: subscript 3 of 'c' is out of bounds 1..2
//  9 |   Real y = c[3].x;
//    |              ^
// 1 error found
// exit: 1
// endResult
