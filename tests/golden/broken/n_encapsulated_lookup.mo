// vmtc: flatten -m Outer.E
// An encapsulated class does not see the constants of its enclosing package (MLS 5.3.1).
package Outer
  constant Real scale = 5;
  encapsulated model E
    Real x = scale;
  end E;
end Outer;

// Result:
// broken/n_encapsulated_lookup.mo:6:14: error[N001]: undefined name 'scale'
//  6 |     Real x = scale;
//    |              ^~~~~
// help: did you mean 'scale'?
// 1 error found
// exit: 1
// endResult
