// MachiningSlot's cut with the tool on a flexible holder: the tool tip moves with the holder's
// deflection (mass m on springs k and dampers d along x and y), and the spindle angle is a state,
// so the cutting force depends on the unknowns and its derivative annotation
// (VMT.Machining.forceDerivative) gives the analytic Jacobian. The tip starts in the block's edge,
// engaged from the first update. The chip load comes from the nominal feed: the engine takes it
// from the velocity it is given, and the holder's vibration velocity (0.1 m/s at 50 um and 300 Hz)
// is no chip (the regenerative chip is issue #14's).
model MillingFeedback
  import VMT.Machining.MillingForce;
  constant Real pi = 3.14159265358979;
  parameter Real feed = 0.015 "m/s";
  parameter Real n = 100 "rev/s";
  parameter Real m = 0.5 "holder mass [kg]";
  parameter Real k = 2e7 "holder stiffness [N/m]";
  parameter Real d = 2000 "holder damping [N.s/m]";
  MillingForce mill(stockMin = {0, -0.01, -0.005}, stockMax = {0.02, 0.01, 0}, resolution = 1e-4, toolDiameter = 0.01,
    flutes = 3, helixAngle = 30, fluteLength = 0.02, tipStart = {0.002, 0, -0.002}, updateInterval = 0.002);
  Real dx(start = 0, fixed = true) "deflection along x [m]";
  Real dy(start = 0, fixed = true) "deflection along y [m]";
  Real vx(start = 0, fixed = true);
  Real vy(start = 0, fixed = true);
  Real angle(start = 0, fixed = true) "spindle angle [rad]";
  Real Idx(start = 0, fixed = true) "integral of dx, for its mean over whole revolutions";
  Real Idy(start = 0, fixed = true);
equation
  mill.x = 0.002 + feed * time + dx;
  mill.y = dy;
  mill.z = -0.002;
  mill.vx = feed;
  mill.vy = 0;
  mill.vz = 0;
  der(angle) = 2 * pi * n;
  mill.phi = angle;
  mill.w = 2 * pi * n;
  der(dx) = vx;
  der(dy) = vy;
  m * der(vx) = mill.Fx - k * dx - d * vx;
  m * der(vy) = mill.Fy - k * dy - d * vy;
  der(Idx) = dx;
  der(Idy) = dy;
  annotation(experiment(StopTime = 0.8, Interval = 0.01, Tolerance = 1e-6));
end MillingFeedback;
