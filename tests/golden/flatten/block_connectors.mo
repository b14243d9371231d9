// vmtc: flatten -m Integrator
// A block whose public connectors are all input or output; its public parameter and its public
// non-connector variable need no prefix (MLS 4.7 restricts only the connector components).
connector RealInput = input Real;
connector RealOutput = output Real;
connector Signals
  input Real a;
  output Real b;
end Signals;
block Integrator
  parameter Real k = 1;
  RealInput u;
  RealOutput y;
  Signals s;
  Real x(start = 0, fixed = true);
equation
  der(x) = k * u;
  y = x;
  s.b = s.a;
end Integrator;

// Result:
// class Integrator
//   parameter Real k = 1;
//   input Real u;
//   output Real y;
//   Real s.a;
//   Real s.b;
//   Real x(start = 0, fixed = true);
// equation
//   der(x) = k * u;
//   y = x;
//   s.b = s.a;
// end Integrator;
// exit: 0
// endResult
