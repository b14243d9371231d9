// vmtc: flatten -m P.M
// Only constants of an enclosing class can be used, not its parameters (MLS 5.3.1). (A package
// cannot declare a parameter at all, I009: `i_package_variable`.)
model P
  parameter Real k = 2;
  model M
    Real x = k;
  end M;
end P;

// Result:
// broken/n_package_nonconstant.mo:7:14: error[N004]: 'k' is declared in the enclosing class 'P' but is not a constant
//  7 |     Real x = k;
//    |              ^
// help: only constants of enclosing classes can be used (MLS 5.3.1)
// 1 error found
// exit: 1
// endResult
