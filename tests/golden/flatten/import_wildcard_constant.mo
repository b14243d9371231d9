// vmtc: flatten -m M
// An unqualified import (import Q.*) makes package constants visible too (MLS 13.2.1).
package Q
  constant Real c = 7;
end Q;
model M
  import Q.*;
  Real x = c;
end M;

// Result:
// class M
//   Real x = 7.0;
// end M;
// exit: 0
// endResult
