// vmtc: flatten -m Fr
// A derivative annotation names a function in the scope of the annotated one (MLS 12.7.1): the
// flat model contains it, and the annotation names it in full (B21).
package P
  function f
    input Real x;
    output Real y;
  algorithm
    y := x;
    annotation(derivative = fder);
  end f;
  function fder
    input Real x;
    input Real dx;
    output Real dy;
  algorithm
    dy := dx;
  end fder;
end P;
model Fr
  Real a = P.f(time);
end Fr;

// Result:
// function P.fder
//   input Real x;
//   input Real dx;
//   output Real dy;
// algorithm
//   dy := dx;
// end P.fder;
//
// function P.f
//   input Real x;
//   output Real y;
// algorithm
//   y := x;
//   annotation(derivative = P.fder);
// end P.f;
//
// class Fr
//   Real a = P.f(time);
// end Fr;
// exit: 0
// endResult
