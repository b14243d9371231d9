// vmtc: flatten -m Machine
// Base classes of the kinds MLS 7.1.3 allows: a model extends a block and a record, a block a
// record, a connector a record, a package a package.
package BaseConstants
  constant Real g = 9.81;
end BaseConstants;
package Constants
  extends BaseConstants;
end Constants;
record Mass
  parameter Real m = 2;
end Mass;
record Geometry
  parameter Real r = 0.1;
end Geometry;
type Voltage = Real(unit = "V");
record Potential
  Voltage v;
end Potential;
connector Pin
  extends Potential;
  flow Real i;
end Pin;
block Gain
  extends Mass;
  input Real u;
  output Real y;
equation
  y = m * u;
end Gain;
model Machine
  extends Gain;
  extends Geometry(r = 0.2);
  Pin p;
equation
  u = Constants.g;
  p.v = y;
end Machine;

// Result:
// class Machine
//   parameter Real m = 2;
//   input Real u;
//   output Real y;
//   parameter Real r = 0.2;
//   Real p.v(unit = "V");
//   Real p.i;
// equation
//   y = m * u;
//   u = 9.81;
//   p.v = y;
// end Machine;
// exit: 0
// endResult
