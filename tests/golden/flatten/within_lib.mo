// vmtc: flatten -m WLib.Examples.UseSpring -L flatten/lib
// A file with 'within WLib;' is inserted into package WLib, which is loaded from the -L directory
// (MLS 13.4); names from the enclosing package (Parts, scale) are visible.
within WLib.Examples;
model UseSpring
  Parts.Spring sp(c = 2 * scale);
equation
  sp.s = time;
end UseSpring;

// Result:
// class WLib.Examples.UseSpring
//   parameter Real sp.c = 2 * 10.0;
//   Real sp.s;
//   Real sp.f;
// equation
//   sp.s = time;
//   sp.f = sp.c * sp.s;
// end WLib.Examples.UseSpring;
// exit: 0
// endResult
