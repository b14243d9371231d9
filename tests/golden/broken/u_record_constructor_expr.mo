// vmtc: flatten -m RecordInExpression
// A record constructor inside an expression (outside the subset: only as a declaration equation).
record Data
  Real a;
end Data;

function g
  input Data d;
  output Real y;
algorithm
  y := d.a;
end g;

model RecordInExpression
  Real y = g(Data(a = time));
end RecordInExpression;

// Result:
// broken/u_record_constructor_expr.mo:15:14: error[U001]: not supported: record constructor 'Data' inside an expression
//  15 |   Real y = g(Data(a = time));
//     |              ^~~~~~~~~~~~~~
// help: use it as the value of a record component declaration
// 1 error found
// exit: 1
// endResult
