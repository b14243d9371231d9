model PrescribedMotion "VMT.Mechanics.Translational.Position moving a mass along an S-curve: index 3, the setpoint is differentiated twice"
  import Translational = VMT.Mechanics.Translational;
  parameter Real m = 3 "moved mass [kg]";
  VMT.CNC.SCurveSetpoint setpoint(L = 0.1, V = 1, A = 10, J = 200, startTime = 0.01);
  Translational.Position drive;
  Translational.Mass body(m = m);
  output Real s "position of the mass";
  output Real v "velocity of the mass";
  output Real a "acceleration of the mass";
  output Real f "cut force of the position source";
equation
  connect(setpoint.s, drive.s_ref);
  connect(drive.flange, body.flange_a);
  s = body.s;
  v = body.v;
  a = body.a;
  f = drive.flange.f;
  annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 5e-4, Tolerance = 1e-8));
end PrescribedMotion;
