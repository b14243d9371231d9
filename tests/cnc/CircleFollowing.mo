// Two axes with continuous P position loops (an ideal velocity drive: der(x) = v_cmd) follow
// a G-code circle from the CNC interpolator, with or without velocity feedforward:
// der(x) = velocityFeedforward * v_set + Kv * (s_set - x).
model CircleFollowing
  parameter String programFile = "circle.nc";
  parameter Real Kv(unit = "1/s") = 20 "position loop gain";
  parameter Real velocityFeedforward = 0;
  VMT.CNC.ProgramInterpolatorWithContourError cnc(programFile = programFile, lookBack = 1, velocityLimit = {1, 1, 1},
    accelerationLimit = {5, 5, 5}, jerkLimit = {50, 50, 50}, contourTolerance = 2e-5, origin = {0.1, 0.2, 0});
  Real x(start = 0.1, fixed = true) "X axis position";
  Real y(start = 0.2, fixed = true) "Y axis position";
  Real setpointRadius = sqrt((cnc.s[1] - 0.1)^2 + (cnc.s[2] - 0.2)^2);
  Real radius = sqrt((x - 0.1)^2 + (y - 0.2)^2);
  Real contourError = cnc.contourError;
equation
  cnc.position = {x, y, 0};
  der(x) = velocityFeedforward * cnc.v[1] + Kv * (cnc.s[1] - x);
  der(y) = velocityFeedforward * cnc.v[2] + Kv * (cnc.s[2] - y);
end CircleFollowing;

// The same machine on a program with an unsupported G code and an unsupported word.
model BrokenProgram
  extends CircleFollowing(programFile = "broken.nc");
end BrokenProgram;
