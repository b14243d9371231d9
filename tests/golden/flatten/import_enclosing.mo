// vmtc: flatten -m P.M
// An unqualified import in an enclosing package is visible in its classes, for types and
// constants alike (MLS 5.3.1, 13.2.1).
package Q
  constant Real c = 7;
  type T = Real(unit = "s");
end Q;
package P
  import Q.*;
  model M
    T x = c;
  end M;
end P;

// Result:
// class P.M
//   Real x(unit = "s") = 7.0;
// end P.M;
// exit: 0
// endResult
