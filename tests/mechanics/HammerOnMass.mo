// A body of mass m on a bushing of stiffness k (undamped) struck along y by VMT's hammer, measured
// by VMT's accelerometer: the textbook single-DOF impact.
model HammerOnMass
  import VMT.Mechanics.Frames;
  parameter Real m = 2 "mass [kg]";
  parameter Real k = 8e5 "stiffness [N/m] (100.7 Hz)";
  parameter Boolean halfSine = false;
  Frames.FixedFrame ground;
  Frames.Bushing spring(c = {k, k, k, 1e3, 1e3, 1e3});
  Frames.RigidBody body(m = m, I = diagonal({1e-3, 1e-3, 1e-3}));
  Frames.HammerImpact hammer(direction = {0, 2, 0}, F0 = 100, T = 1e-3, startTime = 0.01, halfSine = halfSine);
  Frames.Accelerometer sensor;
  output Real a = sensor.a[2] "acceleration along y [m/s2]";
  output Real y = body.frame.u[2] "displacement along y [m]";
  output Real F = hammer.F;
equation
  connect(ground.frame, spring.frame_a);
  connect(spring.frame_b, body.frame);
  connect(hammer.frame, body.frame);
  connect(sensor.frame, body.frame);
end HammerOnMass;
