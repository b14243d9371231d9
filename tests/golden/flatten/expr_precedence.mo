// vmtc: flatten -m ExprPrecedence
// The printer parenthesises exactly where the MLS grammar needs it (MLS 3.2): negative operands,
// non-associative ^, right operands of - and /, and "not a > b" (which parses as not (a > b)).
model ExprPrecedence
  Real a = time;
  Real b = 2;
  Real c = 3;
  Real e1 = a - (-1);
  Real e2 = a * (-b);
  Real e3 = (a ^ b) ^ c;
  Real e4 = a / (b / c);
  Real e5 = a / b / c;
  Real e6 = -(a + b);
  Real e7 = 2 ^ (-1);
  Real e8 = a - (b + c);
  Real e9 = -a * b;
  Real e10 = (-a) * b;
  Real e11 = a + (-1.5);
  Real e12 = 1e20 + 1/3;
  Boolean f1 = not (a > b);
  Boolean f2 = (a > b) == (b > c);
end ExprPrecedence;

// Result:
// class ExprPrecedence
//   Real a = time;
//   Real b = 2;
//   Real c = 3;
//   Real e1 = a - (-1);
//   Real e2 = a * (-b);
//   Real e3 = (a ^ b) ^ c;
//   Real e4 = a / (b / c);
//   Real e5 = a / b / c;
//   Real e6 = -(a + b);
//   Real e7 = 2 ^ (-1);
//   Real e8 = a - (b + c);
//   Real e9 = -a * b;
//   Real e10 = (-a) * b;
//   Real e11 = a + (-1.5);
//   Real e12 = 1e+20 + 1 / 3;
//   Boolean f1 = not a > b;
//   Boolean f2 = (a > b) == (b > c);
// end ExprPrecedence;
// exit: 0
// endResult
