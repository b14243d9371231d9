// vmtc: flatten -m UseHidden
// A protected package constant and a protected function reached with dot notation from outside the
// package (MLS 4.1: protected elements cannot be accessed with dot notation).
package Lib
  constant Real visible = 1;
protected
  constant Real hidden = 2;
  function helper
    input Real x;
    output Real y = 2 * x;
  end helper;
end Lib;
model UseHidden
  Real a = Lib.hidden;
  Real b = Lib.helper(time);
end UseHidden;

// Result:
// broken/n_protected_package_access.mo:14:12: error[N006]: 'hidden' is protected in 'Lib'
//  14 |   Real a = Lib.hidden;
//     |            ^~~~~~~~~~
// help: protected elements cannot be accessed with dot notation from outside their class (MLS 4.1)
// broken/n_protected_package_access.mo:15:12: error[N006]: class 'helper' is protected in 'Lib'
//  15 |   Real b = Lib.helper(time);
//     |            ^~~~~~~~~~~~~~~~
// help: protected elements cannot be accessed with dot notation from outside their class (MLS 4.1)
// 2 errors found
// exit: 1
// endResult
