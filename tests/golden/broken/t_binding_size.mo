// vmtc: flatten -m BS
// MLS 10.6: a declaration equation is an equation and needs the dimensions of its variable.
model BS
  Real x = {1, 2};
  Real y[2] = 1;
  Real z[3] = {1, 2};
end BS;

// Result:
// broken/t_binding_size.mo:4:12: error[T012]: 'x' has size scalar but its declaration equation has size [2]
//  4 |   Real x = {1, 2};
//    |            ^~~~~~
// help: a declaration equation must have the dimensions of its variable (MLS 10.6)
// broken/t_binding_size.mo:5:15: error[T012]: 'y' has size [2] but its declaration equation has size scalar
//  5 |   Real y[2] = 1;
//    |               ^
// help: a declaration equation must have the dimensions of its variable (MLS 10.6)
// broken/t_binding_size.mo:6:15: error[T012]: 'z' has size [3] but its declaration equation has size [2]
//  6 |   Real z[3] = {1, 2};
//    |               ^~~~~~
// help: a declaration equation must have the dimensions of its variable (MLS 10.6)
// 3 errors found
// exit: 1
// endResult
