// vmtc: flatten -m Derived
// Imports are not inherited (MLS 13.2.1): 'gravity' imported in the base class is not visible in
// the class that extends it.
package Constants
  constant Real gravity = 9.81;
end Constants;

model Base
  import Constants.gravity;
  Real weight = gravity;
end Base;

model Derived
  extends Base;
  Real force = 2 * gravity;
end Derived;

// Result:
// broken/n_import_not_inherited.mo:15:20: error[N001]: undefined name 'gravity'
//  15 |   Real force = 2 * gravity;
//     |                    ^~~~~~~
// help: declare it, or check the spelling
// 1 error found
// exit: 1
// endResult
