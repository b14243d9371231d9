// vmtc: flatten -m ImportRenaming
// Renaming import (import S = A.B) and multiple-definition import (import A.{x, y}).
package Constants
  constant Real pi = 3.14159;
  constant Real e = 2.71828;
  package Sub
    constant Integer n = 3;
  end Sub;
end Constants;

model ImportRenaming
  import S = Constants.Sub;
  import Constants.{pi, e};
  parameter Real a = pi * e;
  parameter Integer m = S.n;
end ImportRenaming;

// Result:
// class ImportRenaming
//   parameter Real a = 3.14159 * 2.71828;
//   parameter Integer m = 3;
// end ImportRenaming;
// exit: 0
// endResult
