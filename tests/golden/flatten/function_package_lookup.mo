// vmtc: flatten -m FP
// Lookup inside functions of a package: a package constant used in a function body is folded, a
// function of an enclosing package is called by its full name, and an imported function is
// printed under its full name.
package Lib
  constant Real g = 9.81;
  function weight
    input Real m;
    output Real w;
  algorithm
    w := m * g;
  end weight;
  package Util
    function twice
      input Real x;
      output Real y;
    algorithm
      y := 2 * weight(x);
    end twice;
  end Util;
end Lib;
model FP
  import Lib.Util.twice;
  Real y = twice(time);
end FP;

// Result:
// function Lib.weight
//   input Real m;
//   output Real w;
// algorithm
//   w := m * 9.81;
// end Lib.weight;
//
// function Lib.Util.twice
//   input Real x;
//   output Real y;
// algorithm
//   y := 2 * Lib.weight(x);
// end Lib.Util.twice;
//
// class FP
//   Real y = Lib.Util.twice(time);
// end FP;
// exit: 0
// endResult
