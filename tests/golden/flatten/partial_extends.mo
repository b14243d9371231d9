// vmtc: flatten -m Child
// A partial base class extended by a non-partial model; its declarations and equations are
// inherited and the extends-modification sets the parameter.
partial model TwoPin
  parameter Real R = 1;
  Real v;
  Real i;
equation
  v = R * i;
end TwoPin;

model Child
  extends TwoPin(R = 100);
equation
  i = 0.01;
end Child;

// Result:
// class Child
//   parameter Real R = 100;
//   Real v;
//   Real i;
// equation
//   v = R * i;
//   i = 0.01;
// end Child;
// exit: 0
// endResult
