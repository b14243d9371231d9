// vmtc: flatten -m PackageComponent
// A component whose class is a package.
package P
end P;

model PackageComponent
  P x;
end PackageComponent;

// Result:
// broken/t_package_component.mo:7:5: error[T002]: 'x' cannot be a component of package 'P'
//  7 |   P x;
//    |     ^
// help: components must have a model, block, connector, record or type class
// 1 error found
// exit: 1
// endResult
