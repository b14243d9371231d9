// vmtc: flatten -m P.M
// Lookup order (MLS 5.3.1): an import in the class (import Q.k) is found before the constant k
// of the enclosing package P, and a local parameter m shadows the package constant P.m.
package Q
  constant Real k = 100;
end Q;
package P
  constant Real k = 1;
  constant Real m = 5;
  model M
    import Q.k;
    parameter Real m = 2;
    Real x = k + m;
  end M;
  model N
    parameter Real k = 3;
    Real y = k;
  end N;
  model O
    N n;
    Real z = k + n.k;
  end O;
end P;

// Result:
// class P.M
//   parameter Real m = 2;
//   Real x = 100.0 + m;
// end P.M;
// exit: 0
// endResult
