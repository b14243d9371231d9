// vmtc: --dump=flat -m DumpFlat
// 'vmtc --dump=flat FILE -m Model' prints the same flat model as 'vmtc flatten'.
model DumpFlat
  parameter Real k = 2;
  Real x(start = 1);
equation
  der(x) = -k * x;
end DumpFlat;

// Result:
// class DumpFlat
//   parameter Real k = 2;
//   Real x(start = 1);
// equation
//   der(x) = -k * x;
// end DumpFlat;
// exit: 0
// endResult
