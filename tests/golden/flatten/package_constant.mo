// vmtc: flatten -m Machine.Test
// Package constants, including an element of a constant array, are folded into literals;
// constants of an enclosing package are visible without a prefix (MLS 5.3). (An unqualified
// subscripted constant, gains[2], loses its subscript: see BUGS.md.)
package Machine
  constant Real pi = 3.141592653589793;
  constant Integer axes = 3;
  constant Real gains[3] = {10, 20, 30};
  model Test
    Real w[axes];
    Real g = Machine.gains[2];
  equation
    w = {pi, 2 * pi, Machine.pi / 2};
  end Test;
end Machine;

// Result:
// class Machine.Test
//   Real w[3];
//   Real g = 20.0;
// equation
//   w = {3.141592653589793, 2 * 3.141592653589793, 3.141592653589793 / 2};
// end Machine.Test;
// exit: 0
// endResult
