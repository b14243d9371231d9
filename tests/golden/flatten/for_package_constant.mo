// vmtc: flatten -m PC
// A for-equation that indexes a package constant array with the iterator is unrolled, so each
// element is folded (a kept loop would need the literal {10.0, 20.0, 30.0}[i], which is not
// Modelica).
package P
  constant Real g[3] = {10, 20, 30};
end P;
model PC
  Real x[3];
equation
  for i in 1:3 loop
    x[i] = P.g[i] * time;
  end for;
end PC;

// Result:
// class PC
//   Real x[3];
// equation
//   x[1] = 10.0 * time;
//   x[2] = 20.0 * time;
//   x[3] = 30.0 * time;
// end PC;
// exit: 0
// endResult
