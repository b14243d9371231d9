// vmtc: flatten -m Lib.M
// A package declaring a parameter (MLS 4.7: a package contains only classes and constants).
package Lib
  parameter Real k = 2;
  model M
    Real x = 1;
  end M;
end Lib;

// Result:
// broken/i_package_variable.mo:4:18: error[I009]: 'k' in package 'Lib' is not a constant
//  4 |   parameter Real k = 2;
//    |                  ^
// help: a package contains only classes and constants (MLS 4.7); declare it 'constant' or move it into a model
// 1 error found
// exit: 1
// endResult
