// vmtc: flatten -m ExtendsNested
// Multiple inheritance; an extends-modification reaching into an inherited component
// (extends B(sub(k = 5))); inherited connect() equations are flattened in the derived model.
connector Pin
  Real v;
  flow Real i;
end Pin;

model Part
  parameter Real k = 1;
  Pin p;
equation
  p.v = k;
end Part;

model WithPart
  Part sub;
  Pin port;
equation
  connect(sub.p, port);
end WithPart;

model WithGain
  parameter Real gain = 2;
end WithGain;

model ExtendsNested
  extends WithPart(sub(k = 5));
  extends WithGain(gain = 3);
  Real y = gain * sub.p.v;
end ExtendsNested;

// Result:
// class ExtendsNested
//   parameter Real sub.k = 5;
//   Real sub.p.v;
//   Real sub.p.i;
//   Real port.v;
//   Real port.i;
//   parameter Real gain = 3;
//   Real y = gain * sub.p.v;
// equation
//   sub.p.v = sub.k;
//   sub.p.i - port.i = 0.0;
//   sub.p.v = port.v;
// end ExtendsNested;
// exit: 0
// endResult
