// vmtc: flatten -m Lib.Models.Use
// A model inside nested packages: names in the flat model are relative to the model, the model is
// named by its full path, and a package constant is folded into a literal.
package Lib
  constant Real g = 9.81;
  package Models
    model Use
      Real v(start = 0);
    equation
      der(v) = g;
    end Use;
  end Models;
end Lib;

// Result:
// class Lib.Models.Use
//   Real v(start = 0);
// equation
//   der(v) = 9.81;
// end Lib.Models.Use;
// exit: 0
// endResult
