// vmtc: flatten -m Recursive
// A class that contains a component of its own class.
model Recursive
  Real x;
  Recursive r;
end Recursive;

// Result:
// broken/i_recursive_component.mo:5:13: error[I001]: component 'r' contains itself
//  5 |   Recursive r;
//    |             ^
// help: a class cannot contain a component of its own class
// 1 error found
// exit: 1
// endResult
