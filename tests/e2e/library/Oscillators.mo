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
  // sensors on the undamped mass; linear scales between the frame and a mass and between the masses
  Translational.PositionSensor positionSensor;
  Translational.SpeedSensor speedSensor;
  Translational.AccelerationSensor accelerationSensor;
  VMT.CNC.LinearScale scale1(offset = 0.25) "head on the undamped mass, scale body on the frame";
  VMT.CNC.LinearScale scale12 "head on the undamped mass, scale body on the damped mass";
  output Real x1 "displacement of the undamped mass";
  output Real s1 "position sensor";
  output Real v1 "speed sensor";
  output Real a1 "acceleration sensor";
  output Real r1 "reading of scale1";
  output Real r12 "reading of scale12";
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
  connect(body1.flange_b, positionSensor.flange);
  connect(body1.flange_b, speedSensor.flange);
  connect(body1.flange_b, accelerationSensor.flange);
  connect(ground1.flange, scale1.scale);
  connect(body1.flange_b, scale1.head);
  connect(body2.flange_b, scale12.scale);
  connect(body1.flange_b, scale12.head);
  s1 = positionSensor.s;
  v1 = speedSensor.v;
  a1 = accelerationSensor.a;
  r1 = scale1.s;
  r12 = scale12.s;
  x1 = body1.s;
  x2 = body2.s;
  f2 = springDamper.f;
  phi = disc.phi;
  annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-9));
end Oscillators;
