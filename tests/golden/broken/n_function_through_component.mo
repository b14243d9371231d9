// vmtc: flatten -m Misuse
// Calls through components that name no function: 'k' is a parameter of the component's class,
// not a class; through a component array the name is not looked up in the class (MLS 5.3.2 names
// a function through a scalar component; flatten/function_through_component).
model Holder
  function f
    input Real x;
    output Real y;
  algorithm
    y := 3 * x;
  end f;
  parameter Real k = 2;
end Holder;
model Misuse
  Holder a;
  Holder h[2];
  Real y = a.k(time);
  Real z = h.f(time);
end Misuse;

// Result:
// broken/n_function_through_component.mo:17:12: error[N001]: 'Holder' has no class named 'k'
//  17 |   Real y = a.k(time);
//     |            ^~~~~~~~~
// help: check the spelling
// broken/n_function_through_component.mo:18:12: error[N001]: undefined function 'h.f'
//  18 |   Real z = h.f(time);
//     |            ^~~~~~~~~
// help: no class or library of this name is loaded; add the file, or the library with -L DIR or MODELICAPATH
// 2 errors found
// exit: 1
// endResult
