// vmtc: flatten -m ExprArithmetic
// Arithmetic with the MLS precedences (MLS 3.2): unary minus binds weaker than ^, so -a^2 is
// -(a^2); parentheses that change the meaning are kept, redundant ones dropped; element-wise ops.
model ExprArithmetic
  Real a = time;
  Real b = 2;
  Real c = -a ^ 2;
  Real d = (-a) ^ 2;
  Real e = (a + b) * (a - b) / 2;
  Real f = a - (b - 1);
  Real g = a / (b * 2);
  Real v[2] = {1, 2};
  Real w[2] = v .* v .+ 1;
  Real z[2] = v ./ {2, 4} .^ 2;
end ExprArithmetic;

// Result:
// class ExprArithmetic
//   Real a = time;
//   Real b = 2;
//   Real c = -a ^ 2;
//   Real d = (-a) ^ 2;
//   Real e = (a + b) * (a - b) / 2;
//   Real f = a - (b - 1);
//   Real g = a / (b * 2);
//   Real v[2] = {1, 2};
//   Real w[2] = v .* v .+ 1;
//   Real z[2] = v ./ {2, 4} .^ 2;
// end ExprArithmetic;
// exit: 0
// endResult
