// vmtc: flatten -m Machine.Test
// Package constants, including elements of a constant array (qualified, unqualified, and indexed
// by a parameter, which is then evaluated), are folded into literals; constants of an enclosing
// package are visible without a prefix (MLS 5.3).
package Machine
  constant Real pi = 3.141592653589793;
  constant Integer axes = 3;
  constant Real gains[3] = {10, 20, 30};
  model Test
    Real w[axes];
    parameter Integer j = 3;
    Real g = Machine.gains[2];
    Real g1 = gains[1];
    Real gj = gains[j];
  equation
    w = {pi, 2 * pi, Machine.pi / 2};
  end Test;
end Machine;

// Result:
// class Machine.Test
//   Real w[3];
//   parameter Integer j = 3;
//   Real g = 20.0;
//   Real g1 = 10.0;
//   Real gj = 30.0;
// equation
//   w = {3.141592653589793, 2 * 3.141592653589793, 3.141592653589793 / 2};
// end Machine.Test;
// exit: 0
// endResult
