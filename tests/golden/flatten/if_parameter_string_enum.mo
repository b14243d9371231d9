// vmtc: flatten -m SC2
// if-equations with String and enumeration parameter conditions (MLS 3.5 relations on String and
// enumeration values) are decided during flattening.
type Mode = enumeration(a, b, c);
model SC2
  parameter String name = "fast";
  parameter Mode m = Mode.b;
  Real x;
  Real y;
equation
  if name == "fast" then
    x = 1;
  else
    x = 2;
  end if;
  if m == Mode.b then
    y = 1;
  elseif m > Mode.b then
    y = 2;
  else
    y = 3;
  end if;
end SC2;

// Result:
// type Mode = enumeration(a, b, c);
//
// class SC2
//   parameter String name = "fast";
//   parameter Mode m = Mode.b;
//   Real x;
//   Real y;
// equation
//   x = 1;
//   y = 1;
// end SC2;
// exit: 0
// endResult
