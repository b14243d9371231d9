// A mass on a spring and a damper under the top-level input force F; the output a is the
// acceleration, a derivative of an unknown (der(v)), as an accelerometer measures it.
model SpringMass
  parameter Real m = 2 "mass [kg]";
  parameter Real k = 8e5 "stiffness [N/m]";
  parameter Real d = 40 "damping [N.s/m]";
  input Real F "force [N]";
  Real x(start = 0, fixed = true) "position [m]";
  Real v(start = 0, fixed = true) "velocity [m/s]";
  output Real a = der(v) "acceleration [m/s2]";
equation
  der(x) = v;
  m * der(v) = F - k * x - d * v;
end SpringMass;
