// vmtc: flatten -m ImportWildcard
// Unqualified import (import P.*) of a type and of a function.
package P
  type Force = Real(unit = "N");
  function sq
    input Real x;
    output Real y;
  algorithm
    y := x * x;
  end sq;
end P;

model ImportWildcard
  import P.*;
  Force f = sq(time);
end ImportWildcard;

// Result:
// function P.sq
//   input Real x;
//   output Real y;
// algorithm
//   y := x * x;
// end P.sq;
//
// class ImportWildcard
//   Real f(unit = "N") = P.sq(time);
// end ImportWildcard;
// exit: 0
// endResult
