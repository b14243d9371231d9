// vmtc: flatten -m ImportSingle
// Single-definition import of a type and of a package constant (import A.B.c).
package P
  type Temp = Real(unit = "K", min = 0);
  constant Real T0 = 293.15;
end P;

model ImportSingle
  import P.Temp;
  import P.T0;
  Temp t = T0;
end ImportSingle;

// Result:
// class ImportSingle
//   Real t(unit = "K", min = 0) = 293.15;
// end ImportSingle;
// exit: 0
// endResult
