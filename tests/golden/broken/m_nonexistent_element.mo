// vmtc: flatten -m NonexistentElement
// A modification of an element the class does not have (MLS 7.2).
model Spring
  parameter Real c = 1;
end Spring;

model NonexistentElement
  Spring s(d = 2);
end NonexistentElement;

// Result:
// broken/m_nonexistent_element.mo:8:12: error[M001]: modification of 'd', which is not an element of 'Spring'
//  8 |   Spring s(d = 2);
//    |            ^~~~~
// help: did you mean 'c'?
// 1 error found
// exit: 1
// endResult
