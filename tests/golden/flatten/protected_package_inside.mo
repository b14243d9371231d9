// vmtc: flatten -m Lib.UseHidden
// Protected package elements used from inside the package, by simple and by dotted name (the
// restriction of MLS 4.1 is on access from outside).
package Lib
  constant Real visible = 1;
  model UseHidden
    Real a = Lib.hidden;
    Real b = helper(time);
    Real c = visible;
  end UseHidden;
protected
  constant Real hidden = 2;
  function helper
    input Real x;
    output Real y = 2 * x;
  end helper;
end Lib;

// Result:
// function Lib.helper
//   input Real x;
//   output Real y = 2 * x;
// end Lib.helper;
//
// class Lib.UseHidden
//   Real a = 2.0;
//   Real b = Lib.helper(time);
//   Real c = 1.0;
// end Lib.UseHidden;
// exit: 0
// endResult
