// vmtc: flatten -m UseHolder
// A function called through a scalar component, a.f(x), is looked up in the component's class
// (MLS 5.3.2: a class may be named through a component only in a function call), here also through
// a nested component and a local package: b.a.Helpers.g.
package P
  model Holder
    function f
      input Real x;
      output Real y;
    algorithm
      y := 3 * x;
    end f;
    package Helpers
      function g
        input Real x;
        output Real y;
      algorithm
        y := x + 1;
      end g;
    end Helpers;
    parameter Real k = 2;
  end Holder;
  model Outer
    Holder a;
  end Outer;
end P;
model UseHolder
  P.Holder a;
  P.Outer b;
  Real y = a.f(time);
  Real z = b.a.Helpers.g(y);
end UseHolder;

// Result:
// function P.Holder.f
//   input Real x;
//   output Real y;
// algorithm
//   y := 3 * x;
// end P.Holder.f;
//
// function P.Holder.Helpers.g
//   input Real x;
//   output Real y;
// algorithm
//   y := x + 1;
// end P.Holder.Helpers.g;
//
// class UseHolder
//   parameter Real a.k = 2;
//   parameter Real b.a.k = 2;
//   Real y = P.Holder.f(time);
//   Real z = P.Holder.Helpers.g(y);
// end UseHolder;
// exit: 0
// endResult
