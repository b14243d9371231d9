// vmtc: flatten -m Syntax
// Declaration syntax: several components in one declaration (Real a, b = 2, c(start = 1)), type
// dimensions shared by two names (Real[2] d, e), annotations on components, extends clauses,
// connect() equations and parameters (all dropped), comments inside expressions.
connector Pin
  Real v;
  flow Real i;
end Pin;
model Part
  Pin p annotation(Placement(transformation(extent = {{-10, -10}, {10, 10}})));
end Part;
partial model Base
  parameter Real k = 1 annotation(Evaluate = true);
end Base;
model Syntax "all in one"
  extends Base(k = 2) annotation(IconMap(primitivesVisible = false));
  Real a, b = 2, c(start = 1);
  Real[2] d, e;
  Part p1, p2;
  final parameter Real f = 3 "final" annotation(Dialog(group = "g"));
equation
  connect(p1.p, p2.p) annotation(Line(points = {{0, 0}, {1, 1}}, color = {0, 0, 255}));
  a = b /* inline comment */ + c;
  der(c) = -c;
  d = {1, 2};
  e = d;
end Syntax;

// Result:
// class Syntax "all in one"
//   parameter Real k = 2;
//   Real a;
//   Real b = 2;
//   Real c(start = 1);
//   Real d[2];
//   Real e[2];
//   Real p1.p.v;
//   Real p1.p.i;
//   Real p2.p.v;
//   Real p2.p.i;
//   final parameter Real f = 3 "final";
// equation
//   a = b + c;
//   der(c) = -c;
//   d = {1, 2};
//   e = d;
//   p1.p.i + p2.p.i = 0.0;
//   p1.p.v = p2.p.v;
// end Syntax;
// exit: 0
// endResult
