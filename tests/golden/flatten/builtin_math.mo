// vmtc: flatten -m BuiltinMath
// Mathematical built-ins (MLS 3.7): abs sign sqrt, the trigonometric and exponential functions,
// min max and the event-generating integer floor ceil mod rem div.
model BuiltinMath
  Real x = time - 0.5;
  Real a = abs(x) + sign(x) + sqrt(1 + x ^ 2);
  Real t = sin(x) + cos(x) + tan(x) + asin(0.5) + acos(0.5) + atan(x) + atan2(x, 1);
  Real h = sinh(x) + cosh(x) + tanh(x) + exp(x) + log(2) + log10(100);
  Real m = min(x, 0) + max(x, 0);
  Integer i = integer(10 * x);
  Real f = floor(x) + ceil(x);
  Real r = mod(time, 2) + rem(time, 2) + div(time, 2);
end BuiltinMath;

// Result:
// class BuiltinMath
//   Real x = time - 0.5;
//   Real a = abs(x) + sign(x) + sqrt(1 + x ^ 2);
//   Real t = sin(x) + cos(x) + tan(x) + asin(0.5) + acos(0.5) + atan(x) + atan2(x, 1);
//   Real h = sinh(x) + cosh(x) + tanh(x) + exp(x) + log(2) + log10(100);
//   Real m = min(x, 0) + max(x, 0);
//   Integer i = integer(10 * x);
//   Real f = floor(x) + ceil(x);
//   Real r = mod(time, 2) + rem(time, 2) + div(time, 2);
// end BuiltinMath;
// exit: 0
// endResult
