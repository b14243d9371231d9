// vmtc: flatten -m Chain
// A chain of springs: a component array with an array modification, a for-equation over
// connect() with a parameter bound (unrolled), a top-level (outside) connector with sign -, and
// the free end sp[3].b.f = 0.
connector Flange
  Real s;
  flow Real f;
end Flange;
model Spring
  parameter Real c = 1;
  Flange a;
  Flange b;
equation
  a.f = c * (a.s - b.s);
  a.f + b.f = 0;
end Spring;
model Chain
  parameter Integer n = 3;
  Spring sp[n](c = {10, 20, 30});
  Flange left;
equation
  connect(left, sp[1].a);
  for i in 1:n - 1 loop
    connect(sp[i].b, sp[i + 1].a);
  end for;
end Chain;

// Result:
// class Chain
//   parameter Integer n = 3;
//   parameter Real sp[1].c = 10;
//   Real sp[1].a.s;
//   Real sp[1].a.f;
//   Real sp[1].b.s;
//   Real sp[1].b.f;
//   parameter Real sp[2].c = 20;
//   Real sp[2].a.s;
//   Real sp[2].a.f;
//   Real sp[2].b.s;
//   Real sp[2].b.f;
//   parameter Real sp[3].c = 30;
//   Real sp[3].a.s;
//   Real sp[3].a.f;
//   Real sp[3].b.s;
//   Real sp[3].b.f;
//   Real left.s;
//   Real left.f;
// equation
//   sp[1].a.f = sp[1].c * (sp[1].a.s - sp[1].b.s);
//   sp[1].a.f + sp[1].b.f = 0;
//   sp[2].a.f = sp[2].c * (sp[2].a.s - sp[2].b.s);
//   sp[2].a.f + sp[2].b.f = 0;
//   sp[3].a.f = sp[3].c * (sp[3].a.s - sp[3].b.s);
//   sp[3].a.f + sp[3].b.f = 0;
//   -left.f + sp[1].a.f = 0.0;
//   left.s = sp[1].a.s;
//   sp[1].b.f + sp[2].a.f = 0.0;
//   sp[1].b.s = sp[2].a.s;
//   sp[2].b.f + sp[3].a.f = 0.0;
//   sp[2].b.s = sp[3].a.s;
//   sp[3].b.f = 0.0;
// end Chain;
// exit: 0
// endResult
