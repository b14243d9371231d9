// vmtc: flatten -m DeclEquation
// Declaration equations of variables, parameters and arrays are kept as bindings; a binding may
// use a parameter declared later.
model DeclEquation
  Real x = 2 * k + time;
  parameter Real k = 3;
  Real y[2] = {x, -x};
  Integer i = integer(x);
  Boolean b = x > 4;
  String s = "text";
end DeclEquation;

// Result:
// class DeclEquation
//   Real x = 2 * k + time;
//   parameter Real k = 3;
//   Real y[2] = {x, -x};
//   Integer i = integer(x);
//   Boolean b = x > 4;
//   String s = "text";
// end DeclEquation;
// exit: 0
// endResult
