// Robertson's kinetics with the root functions of the SUNDIALS idaRoberts_dns example:
// y3 = 0.01 and y1 = 1e-4, recorded as the times the relations first become true.
model RobertsonRoots
  Real y1(start = 1, fixed = true), y2(start = 0, fixed = true), y3(start = 0);
  discrete Real y3Reached(start = -1) "time at which y3 reaches 0.01";
  discrete Real y1Reached(start = -1) "time at which y1 falls to 1e-4";
equation
  der(y1) = -0.04 * y1 + 1e4 * y2 * y3;
  der(y2) = 0.04 * y1 - 1e4 * y2 * y3 - 3e7 * y2 ^ 2;
  0 = y1 + y2 + y3 - 1;
  when y3 > 0.01 then
    y3Reached = time;
  end when;
  when y1 < 1e-4 then
    y1Reached = time;
  end when;
  annotation(experiment(StopTime = 4e7, Tolerance = 1e-8));
end RobertsonRoots;
