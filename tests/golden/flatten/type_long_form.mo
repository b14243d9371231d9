// vmtc: flatten -m TypeLongForm
// A long-form type extending a predefined type (type T extends Real(...); end T;) behaves like
// the short form; a type built on another type merges both modifications.
type Angle
  extends Real(unit = "rad", quantity = "Angle");
end Angle;

type SmallAngle = Angle(min = -0.1, max = 0.1);

model TypeLongForm
  Angle phi = time;
  SmallAngle psi(max = 0.05) = 0;
end TypeLongForm;

// Result:
// class TypeLongForm
//   Real phi(quantity = "Angle", unit = "rad") = time;
//   Real psi(quantity = "Angle", unit = "rad", min = -0.1, max = 0.05) = 0;
// end TypeLongForm;
// exit: 0
// endResult
