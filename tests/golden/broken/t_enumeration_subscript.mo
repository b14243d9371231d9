// vmtc: flatten -m WrongIndex
// Subscripts whose type does not index the dimension (MLS 10.5): an enumeration literal for an
// Integer dimension, a literal of another enumeration, a Boolean for an enumeration dimension
// (flatten/enumeration_dimension and flatten/boolean_dimension hold the valid forms).
type E = enumeration(a, b, c);
type F = enumeration(p, q);
model WrongIndex
  Real x[3];
  Real z[E];
  Real u[F];
equation
  x[E.a] = 1;
  x[2:3] = {2, 3};
  z[F.p] = 1;
  z[E.b:E.c] = {2, 3};
  u[true] = 0;
  u[F.q] = 1;
end WrongIndex;

// Result:
// broken/t_enumeration_subscript.mo:12:5: error[T020]: subscript E.a does not index 'x', whose dimension is indexed by Integer
//  12 |   x[E.a] = 1;
//     |     ^~~
// help: an array declared x[E] is indexed by values of E, x[n] by Integers (MLS 10.5)
// broken/t_enumeration_subscript.mo:14:5: error[T020]: subscript F.p does not index 'z', whose dimension is indexed by E
//  14 |   z[F.p] = 1;
//     |     ^~~
// help: an array declared x[E] is indexed by values of E, x[n] by Integers (MLS 10.5)
// broken/t_enumeration_subscript.mo:16:5: error[T020]: subscript true does not index 'u', whose dimension is indexed by F
//  16 |   u[true] = 0;
//     |     ^~~~
// help: an array declared x[E] is indexed by values of E, x[n] by Integers (MLS 10.5)
// 3 errors found
// exit: 1
// endResult
