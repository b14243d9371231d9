// vmtc: flatten -m P.M
// 'class extends' is outside the supported subset (U001).
package P
  model Base
    Real x = 1;
  end Base;
  model M
    model extends Base
      Real y = 2;
    end Base;
  end M;
end P;

// Result:
// broken/u_class_extends.mo:8:11: error[U001]: not supported: class extends
//  8 |     model extends Base
//    |           ^~~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// 1 error found
// exit: 1
// endResult
