// vmtc: flatten -m BuiltinArguments
// Built-in operators given arguments of the wrong type (MLS 3.7): edge of a Real, der of a
// Boolean, abs of a String, integer of a Boolean.
model BuiltinArguments
  Real x = time;
  Boolean b = x > 1;
  Boolean e = edge(x);
  Real d = der(b);
  Real a = abs("s");
  Integer n = integer(b);
end BuiltinArguments;

// Result:
// broken/t_builtin_argument_types.mo:7:20: error[T026]: 'edge' needs a Boolean argument, not Real
//  7 |   Boolean e = edge(x);
//    |                    ^
// help: edge(b) is true when b changes to true; compare numbers first, e.g. edge(x > 0) (MLS 3.7.3)
// broken/t_builtin_argument_types.mo:8:16: error[T026]: 'der' needs a Real or Integer argument, not Boolean
//  8 |   Real d = der(b);
//    |                ^
// help: pass a number (MLS 3.7)
// broken/t_builtin_argument_types.mo:9:16: error[T026]: 'abs' needs a Real or Integer argument, not String
//  9 |   Real a = abs("s");
//    |                ^~~
// help: pass a number (MLS 3.7)
// broken/t_builtin_argument_types.mo:10:23: error[T026]: 'integer' needs a Real or Integer argument, not Boolean
//  10 |   Integer n = integer(b);
//     |                       ^
// help: pass a number (MLS 3.7)
// broken/t_builtin_argument_types.mo:9:12: error[T020]: 'a' is Real but is given a value of type String
//  9 |   Real a = abs("s");
//    |            ^~~~~~~~
// help: give it a value of its own type (MLS 10.6.13 allows Integer where Real is expected, not the reverse)
// 5 errors found
// exit: 1
// endResult
