// vmtc: flatten -m P.O
// Lookup order (MLS 5.3.1): a local element shadows a constant of the enclosing package; in O the
// name k is the package constant P.k (folded) while n.k is the component of N.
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
// class P.O
//   parameter Real n.k = 3;
//   Real n.y = n.k;
//   Real z = 1.0 + n.k;
// end P.O;
// exit: 0
// endResult
