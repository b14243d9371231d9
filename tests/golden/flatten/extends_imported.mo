// vmtc: flatten -m EI
// An extends clause naming its base through a renaming import (extends L.Base), and a partial
// base extended by a model in a sub-package with a fully qualified name.
package Lib
  partial model Base
    parameter Real k = 1;
    Real x = k * time;
  end Base;
  package Sub
    model Leaf
      extends Lib.Base(k = 2);
    end Leaf;
  end Sub;
end Lib;
model EI
  import L = Lib;
  extends L.Base(k = 3);
  L.Sub.Leaf leaf;
end EI;

// Result:
// class EI
//   parameter Real k = 3;
//   Real x = k * time;
//   parameter Real leaf.k = 2;
//   Real leaf.x = leaf.k * time;
// end EI;
// exit: 0
// endResult
