// Initialization beyond start values of states (MLS 8.6):
//  - a mass hanging on a spring-damper starts in static equilibrium (initial equation
//    der(v) = 0, der(s) = 0) and stays there;
//  - a first-order lag starts in steady state (der(y) = 0);
//  - a second oscillator starts from a fixed start value of its spring force, which is an
//    algebraic variable, and v3 = 0.
model InitialSteadyState
  parameter Real m = 2 "mass [kg]";
  parameter Real k = 1000 "stiffness [N/m]";
  parameter Real d = 10 "damping [N.s/m]";
  parameter Real g = 9.81 "gravity [m/s2]";
  parameter Real T = 0.1 "time constant [s]";
  parameter Real u = 3 "input of the lag";
  Real s "position of the hanging mass [m], up";
  Real v;
  Real y "output of the lag";
  Real s3 "position of the second mass [m]";
  Real v3;
  Real force(start = 50, fixed = true) "spring force of the second oscillator [N]";
equation
  der(s) = v;
  m * der(v) = -k * s - d * v - m * g;
  T * der(y) = u - y;
  der(s3) = v3;
  m * der(v3) = -force - d * v3;
  force = k * s3;
initial equation
  der(s) = 0;
  der(v) = 0;
  der(y) = 0;
  v3 = 0;
  annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
end InitialSteadyState;
