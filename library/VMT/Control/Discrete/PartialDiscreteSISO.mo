within VMT.Control.Discrete;
partial block PartialDiscreteSISO "Base of sampled blocks with one input and one output"
  parameter Units.Time Ts(min = 0) = 1e-3 "sample period";
  parameter Units.Time startTime = 0 "time of the first sample";
  parameter Real y_start = 0 "output before the first sample";
  extends Control.SISO(y(start = y_start, fixed = true));
  annotation(Documentation(info = "<html><p>Sample period <code>Ts</code>, first sample at <code>startTime</code>; the output holds <code>y_start</code> until then.</p></html>"));
end PartialDiscreteSISO;
