within VMT.Control;
block Step "Step signal: offset, then offset + height from startTime on"
  extends SO;
  parameter Real height = 1 "height of the step";
  parameter Real offset = 0 "output before the step";
  parameter Units.Time startTime = 0 "time of the step";
equation
  y = offset + (if time < startTime then 0 else height);
  annotation(Documentation(info = "<html><p><code>y = offset</code> for <code>time &lt; startTime</code>, <code>y = offset + height</code> afterwards.</p></html>"));
end Step;
