// vmtc: flatten -m E
// MLS 7.2.5: without each, an array attribute needs one value per element.
model E
  Real x[3](start = 1);
  Real z[2](start = {1, 2, 3});
equation
  der(x) = -x;
  der(z) = -z;
end E;

// Result:
// broken/t_attribute_size.mo:5:21: error[T012]: attribute 'start' of 'z' has size [3] but the variable has size [2]
//  5 |   Real z[2](start = {1, 2, 3});
//    |                     ^~~~~~~~~
// help: give one value per element, or write 'each start = ...'
// 1 error found
// exit: 1
// endResult
