// A straight full-immersion slot at constant feed through VMT.Machining.MillingForce: a flat end
// mill D = 10 mm, 3 flutes, helix 30 deg, axial depth 2 mm, 100 rev/s, 0.05 mm per tooth
// (15 mm/s), in a 20 x 20 x 5 mm block of Al7075-T6. The cutter's edge reaches the block at
// t = 1/15 s, its axis (full immersion from then on) at t = 0.4 s; Ix, Iy, Iz, Itorque integrate
// the force and the spindle torque so that run_e2e.py takes their means over whole revolutions.
// The machined block is written to MachiningSlot.stl (in the working directory) at the end.
model MachiningSlot
  import VMT.Machining.MillingForce;
  constant Real pi = 3.14159265358979;
  parameter Real feed = 0.015 "m/s";
  parameter Real n = 100 "rev/s";
  MillingForce mill(stockMin = {0, -0.01, -0.005}, stockMax = {0.02, 0.01, 0}, resolution = 1e-4, toolDiameter = 0.01,
    flutes = 3, helixAngle = 30, fluteLength = 0.02, tipStart = {-0.006, 0, -0.002}, updateInterval = 0.005,
    stlFile = "MachiningSlot.stl");
  Real Ix(start = 0, fixed = true);
  Real Iy(start = 0, fixed = true);
  Real Iz(start = 0, fixed = true);
  Real Itorque(start = 0, fixed = true);
equation
  mill.x = -0.006 + feed * time;
  mill.y = 0;
  mill.z = -0.002;
  mill.vx = feed;
  mill.vy = 0;
  mill.vz = 0;
  mill.phi = 2 * pi * n * time;
  mill.w = 2 * pi * n;
  der(Ix) = mill.Fx;
  der(Iy) = mill.Fy;
  der(Iz) = mill.Fz;
  der(Itorque) = mill.torque;
  annotation(experiment(StopTime = 0.8, Interval = 0.01, Tolerance = 1e-6));
end MachiningSlot;
