// vmtc: flatten -m PartialComponent
// A component of a partial class (MLS 4.4.2.1).
partial model Base
  Real x;
end Base;

model PartialComponent
  Base b;
end PartialComponent;

// Result:
// broken/i_partial_component.mo:8:3: error[I003]: component 'b' has the partial class 'Base'
//  8 |   Base b;
//    |   ^~~~
// help: use a non-partial class that extends it
// 1 error found
// exit: 1
// endResult
