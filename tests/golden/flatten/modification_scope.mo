// vmtc: flatten -m SC
// Names in a modification are looked up where the modification is written (MLS 7.2): in
// Sub s(k = p) inside Mid, p is Mid.p (m.p), not s.p; a default binding k = p inside Sub is s.p;
// an extends-modification is resolved in the extending class.
model Sub
  parameter Real p = 1;
  parameter Real k = p;
end Sub;
model Mid
  parameter Real p = 10;
  Sub s(k = p);
  Sub t;
end Mid;
model Base
  parameter Real p = 100;
  Real y = p;
end Base;
model SC
  parameter Real q = 1000;
  Mid m(s(p = q));
  extends Base(y = 2 * p + q);
end SC;

// Result:
// class SC
//   parameter Real p = 100;
//   Real y = 2 * p + q;
//   parameter Real q = 1000;
//   parameter Real m.p = 10;
//   parameter Real m.s.p = q;
//   parameter Real m.s.k = m.p;
//   parameter Real m.t.p = 1;
//   parameter Real m.t.k = m.t.p;
// end SC;
// exit: 0
// endResult
