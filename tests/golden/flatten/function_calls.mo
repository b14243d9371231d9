// vmtc: flatten -m Fn
// Functions calling functions (each flattened once, under its full name), a recursive function,
// a protected local with a binding, and an input default that depends on another input.
package Lib
  function fact
    input Integer n;
    output Integer y;
  algorithm
    y := if n <= 1 then 1 else n * fact(n - 1);
  end fact;
  function scaled
    input Real x;
    input Real k = 2 * x;
    output Real y;
  algorithm
    y := helper(x) * k;
  end scaled;
  function helper
    input Real x;
    output Real y;
  protected
    Real t = x + 1;
  algorithm
    y := t * t;
  end helper;
end Lib;
model Fn
  parameter Integer n = 4;
  Real a = Lib.fact(n);
  Real b = Lib.scaled(time);
end Fn;

// Result:
// function Lib.fact
//   input Integer n;
//   output Integer y;
// algorithm
//   y := if n <= 1 then 1 else n * Lib.fact(n - 1);
// end Lib.fact;
//
// function Lib.helper
//   input Real x;
//   output Real y;
// protected
//   Real t = x + 1;
// algorithm
//   y := t * t;
// end Lib.helper;
//
// function Lib.scaled
//   input Real x;
//   input Real k = 2 * x;
//   output Real y;
// algorithm
//   y := Lib.helper(x) * k;
// end Lib.scaled;
//
// class Fn
//   parameter Integer n = 4;
//   Real a = Lib.fact(n);
//   Real b = Lib.scaled(time);
// end Fn;
// exit: 0
// endResult
