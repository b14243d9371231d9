model CurrentLoopStep "VMT.CNC.CurrentLoop: step response of the closed current loop"
  VMT.Control.Step setpoint(height = 100, startTime = 0.01) "force (current) setpoint step [N]";
  VMT.CNC.CurrentLoop currentLoop(T_el = 2e-3, Kp = 10);
equation
  connect(setpoint.y, currentLoop.u);
  annotation(experiment(StartTime = 0, StopTime = 0.02, Interval = 1e-4, Tolerance = 1e-10));
end CurrentLoopStep;
