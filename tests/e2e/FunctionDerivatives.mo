// Index reduction through user functions with derivative annotations (MLS 12.7.1): a mass whose
// position is prescribed by a function of time; the force needs the second derivative, so the
// constraint is differentiated twice through position -> positionDer -> positionDer2. decay(z)
// depends on a state: its derivative annotation gives the analytic Jacobian.
model FunctionDerivatives
  function position
    input Real t;
    input Real amplitude;
    output Real s;
  algorithm
    s := amplitude * sin(t);
    annotation(derivative = positionDer);
  end position;
  function positionDer
    input Real t;
    input Real amplitude;
    input Real dt;
    input Real damplitude;
    output Real ds;
  algorithm
    ds := amplitude * cos(t) * dt + damplitude * sin(t);
    annotation(derivative = positionDer2);
  end positionDer;
  function positionDer2
    input Real t;
    input Real amplitude;
    input Real dt;
    input Real damplitude;
    input Real ddt;
    input Real ddamplitude;
    input Real dddt;
    input Real dddamplitude;
    output Real dds;
  algorithm
    dds := -amplitude * sin(t) * dt * ddt + ddamplitude * cos(t) * dt + amplitude * cos(t) * dddt
           + dddamplitude * sin(t) + damplitude * cos(t) * ddt;
  end positionDer2;
  function decay
    input Real u;
    output Real y;
  algorithm
    y := u / 2;
    annotation(derivative = decayDer);
  end decay;
  function decayDer
    input Real u;
    input Real du;
    output Real dy;
  algorithm
    dy := du / 2;
  end decayDer;
  parameter Real m = 2 "mass [kg]";
  parameter Real a = 0.05 "amplitude [m]";
  Real s "position [m]";
  Real v "velocity [m/s]";
  Real f "force on the mass [N]";
  Real z(start = 1, fixed = true) "z = exp(-t/2)";
equation
  s = position(time, a);
  der(s) = v;
  m * der(v) = f;
  der(z) = -decay(z);
  annotation(experiment(StopTime = 3, Interval = 0.05, Tolerance = 1e-8));
end FunctionDerivatives;
