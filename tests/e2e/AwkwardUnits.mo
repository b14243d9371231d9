// Initialization in awkward units: a hydraulic cylinder (pressure about 7e6 Pa, flows of
// 1e-5 m3/s) presses, through a lever whose moments are in N.mm, against a very stiff
// hardening torsion spring, so that the piston moves by about 1e-9 m. The initial equations ask
// for the static equilibrium (der(p) = 0, der(x) = 0, der(v) = 0); the residual rows are of
// order 1e9 Pa/s, 1e-9 m/s and 1e3 N at the start values.
model AwkwardUnits
  parameter Real pS = 2e7 "supply pressure [Pa]";
  parameter Real Kv = 2e-9 "orifice coefficient, Q = Kv sqrt(pS - p) [m3/(s.Pa^0.5)]";
  parameter Real G = 1e-12 "leakage conductance [m3/(s.Pa)]";
  parameter Real E = 1.4e9 "bulk modulus of the oil [Pa]";
  parameter Real V = 1e-5 "chamber volume [m3]";
  parameter Real A = 1e-4 "piston area [m2]";
  parameter Real r = 50 "lever arm [mm]";
  parameter Real M0 = 1e3 "moment scale of the torsion spring [N.mm]";
  parameter Real phi0 = 5e-9 "angle scale of the torsion spring [rad]";
  parameter Real m = 0.5 "piston mass [kg]";
  parameter Real d = 2e4 "damping [N.s/m]";
  Real p(start = 1e7, nominal = 1e7) "chamber pressure [Pa]";
  Real x(start = 0, nominal = 1e-9) "piston displacement [m]";
  Real v(start = 0, nominal = 1e-6) "piston velocity [m/s]";
  Real phi(nominal = 1e-8) "lever angle [rad]";
  Real M(nominal = 1e4) "spring moment [N.mm]";
equation
  der(p) = E / V * (Kv * sqrt(pS - p) - G * p - A * v);
  der(x) = v;
  m * der(v) = p * A - M / r - d * v;
  phi = x / (r / 1000);
  M = M0 * sinh(phi / phi0);
initial equation
  der(p) = 0;
  der(x) = 0;
  der(v) = 0;
  annotation(experiment(StopTime = 0.01, Interval = 1e-4, Tolerance = 1e-8));
end AwkwardUnits;
