// vmtc: check -m MillingForceCheck
// VMT.Machining.MillingForce driven along a straight line. Hand count: unknowns are the 8 inputs
// (x, y, z, vx, vy, vz, phi, w), the outputs Fx, Fy, Fz, torque and the discrete 'updates': 13;
// equations are the 8 below, the 4 force equations and the when-equation: 13. Parameters: the
// stock box (2 x 3), tipStart (3), resolution, toolShape, toolDiameter, flutes, helixAngle,
// fluteLength, cornerRadius, the 6 coefficients, updateInterval, stlFile and the external object
// 'process': 25. The 8 inputs are known expressions of time (aliases); the 4 force equations and
// the update are explicit assignments (no states).
model MillingForceCheck
  VMT.Machining.MillingForce mill(tipStart = {-0.01, 0, -0.002});
equation
  mill.x = -0.01 + 0.02 * time;
  mill.y = 0;
  mill.z = -0.002;
  mill.vx = 0.02;
  mill.vy = 0;
  mill.vz = 0;
  mill.phi = 600 * time;
  mill.w = 600;
end MillingForceCheck;

// Result:
// model MillingForceCheck
//   variables:        38 scalars (13 unknowns, 0 top-level inputs, 25 parameters, 0 constants)
//   state candidates: 0
//   equations:        13 (0 initial)
//   balanced:         yes
//   aliases removed:  8
//   index:            1 (0 equations differentiated)
//   states:           0: none
//   dummy derivatives: 0: none
//   blocks:           5 (5 explicit assignments)
//   implicit system:  0 equations, 0 algebraic loops (largest 0)
//   initialization:   0 conditions (0 given, 0 states at their start values), start values of the states
// exit: 0
// endResult
