// vmtc: flatten -m Top
// Modification precedence (MLS 7.2): the outer modification on the component (c(a = 3)) beats the
// extends-modification (a = 2), which beats the declaration's own value (a = 1).
model Base
  parameter Real a = 1;
  parameter Real b = 10;
end Base;

model Mid
  extends Base(a = 2, b = 20);
end Mid;

model Top
  Mid c(a = 3);
  Mid d;
end Top;

// Result:
// class Top
//   parameter Real c.a = 3;
//   parameter Real c.b = 20;
//   parameter Real d.a = 2;
//   parameter Real d.b = 20;
// end Top;
// exit: 0
// endResult
