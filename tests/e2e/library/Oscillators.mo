model Oscillators "Free vibration of three one-degree-of-freedom oscillators built from VMT.Mechanics"
  import Translational = VMT.Mechanics.Translational;
  import Rotational = VMT.Mechanics.Rotational;
  parameter Real m = 2 "mass of both translational oscillators [kg]";
  parameter Real c = 5e3 "stiffness of both translational springs [N/m]";
  parameter Real d = 20 "damping of the damped oscillator [N.s/m]";
  parameter Real x0 = 0.01 "initial displacement of both masses [m]";
  parameter Real J = 0.5 "moment of inertia of the torsional oscillator [kg.m2]";
  parameter Real k_t = 800 "torsional stiffness [N.m/rad]";
  parameter Real phi0 = 0.1 "initial twist of the torsional oscillator [rad]";
  // undamped: ground -- Spring -- Mass
  Translational.Fixed ground1;
  Translational.Spring spring(c = c);
  Translational.Mass body1(m = m, s(start = x0, fixed = true), v(start = 0, fixed = true));
  // damped: ground -- SpringDamper -- Mass (the spring-damper's relative states carry the start values)
  Translational.Fixed ground2;
  Translational.SpringDamper springDamper(c = c, d = d, s_rel(start = x0, fixed = true), v_rel(start = 0, fixed = true));
  Translational.Mass body2(m = m);
  // torsional: fixed -- Rotational.Spring -- Inertia
  Rotational.Fixed frame;
  Rotational.Spring shaft(c = k_t);
  Rotational.Inertia disc(J = J, phi(start = phi0, fixed = true), w(start = 0, fixed = true));
  output Real x1 "displacement of the undamped mass";
  output Real x2 "displacement of the damped mass";
  output Real f2 "force of the spring-damper";
  output Real phi "angle of the disc";
equation
  connect(ground1.flange, spring.flange_a);
  connect(spring.flange_b, body1.flange_a);
  connect(ground2.flange, springDamper.flange_a);
  connect(springDamper.flange_b, body2.flange_a);
  connect(frame.flange, shaft.flange_a);
  connect(shaft.flange_b, disc.flange_a);
  x1 = body1.s;
  x2 = body2.s;
  f2 = springDamper.f;
  phi = disc.phi;
  annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-9));
end Oscillators;
