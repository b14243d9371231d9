// vmtc: flatten -m NoElement
// A dotted name into a component that has no such element.
model Sub
  Real speed;
end Sub;

model NoElement
  Sub s;
  Real y = s.sped;
end NoElement;

// Result:
// broken/n_no_element.mo:9:12: error[N001]: 's' has no element 'sped'
//  9 |   Real y = s.sped;
//    |            ^~~~~~
// help: did you mean 'speed'?
// 1 error found
// exit: 1
// endResult
