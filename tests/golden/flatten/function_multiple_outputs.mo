// vmtc: flatten -m FunctionMultipleOutputs
// A function with two outputs called in an equation (a, b) = f(x), and with one output ignored
// (MLS 12.4.3); a call as expression gives the first output.
function polar
  input Real x;
  input Real y;
  output Real r;
  output Real phi;
algorithm
  r := sqrt(x ^ 2 + y ^ 2);
  phi := atan2(y, x);
end polar;

model FunctionMultipleOutputs
  Real r;
  Real phi;
  Real r2;
  Real r3;
equation
  (r, phi) = polar(time, 1);
  (r2, ) = polar(1, time);
  r3 = polar(2, 2);
end FunctionMultipleOutputs;

// Result:
// function polar
//   input Real x;
//   input Real y;
//   output Real r;
//   output Real phi;
// algorithm
//   r := sqrt(x ^ 2 + y ^ 2);
//   phi := atan2(y, x);
// end polar;
//
// class FunctionMultipleOutputs
//   Real r;
//   Real phi;
//   Real r2;
//   Real r3;
// equation
//   (r, phi) = polar(time, 1);
//   (r2, ) = polar(1, time);
//   r3 = polar(2, 2);
// end FunctionMultipleOutputs;
// exit: 0
// endResult
