// vmtc: flatten -m Pkg
// -m names a package.
package Pkg
  model M
    Real x = 1;
  end M;
end Pkg;

// Result:
// broken/d_package_as_model.mo:3:9: error[D003]: 'Pkg' is a package, not a model
//  3 | package Pkg
//    |         ^~~
// help: name a model, block or class with -m
// 1 error found
// exit: 1
// endResult
