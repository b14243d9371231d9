// vmtc: flatten -m Q1
// Modification precedence through several levels (MLS 7.2): short type < declaration < outer
// component modification; an extends-modification of an inherited attribute; a matrix
// modification of a 2-D component array split by index; a parameter bound to an element of it.
type T = Real(start = 1, unit = "m");
model A
  T x(start = 2);
  parameter Real k = 1;
end A;
model B
  A a(x(start = 3));
  A b;
  extends A(x(start = 5), k = 7);
end B;
model Cell
  parameter Real k = 0;
end Cell;
model Q1
  B bb(a(k = 4));
  Cell c[2, 2](k = [1, 2; 3, 4]);
  parameter Real p = c[2, 1].k;
end Q1;

// Result:
// class Q1
//   Real bb.x(unit = "m", start = 5);
//   parameter Real bb.k = 7;
//   Real bb.a.x(unit = "m", start = 3);
//   parameter Real bb.a.k = 4;
//   Real bb.b.x(unit = "m", start = 2);
//   parameter Real bb.b.k = 1;
//   parameter Real c[1,1].k = 1;
//   parameter Real c[1,2].k = 2;
//   parameter Real c[2,1].k = 3;
//   parameter Real c[2,2].k = 4;
//   parameter Real p = c[2,1].k;
// end Q1;
// exit: 0
// endResult
