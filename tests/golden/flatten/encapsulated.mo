// vmtc: flatten -m Outer.E
// An encapsulated class sees nothing of its enclosing scope except through imports (MLS 5.3.1).
package Outer
  constant Real k = 5;
  encapsulated model E
    import Outer.k;
    Real x = k;
  end E;
end Outer;

// Result:
// class Outer.E
//   Real x = 5.0;
// end Outer.E;
// exit: 0
// endResult
