// vmtc: flatten -m P.M
// Only constants of an enclosing package can be used, not its parameters (MLS 5.3.1).
package P
  parameter Real k = 2;
  model M
    Real x = k;
  end M;
end P;

// Result:
// broken/n_package_nonconstant.mo:6:14: error[N004]: 'k' is declared in the enclosing class 'P' but is not a constant
//  6 |     Real x = k;
//    |              ^
// help: only constants of enclosing classes can be used (MLS 5.3.1)
// 1 error found
// exit: 1
// endResult
