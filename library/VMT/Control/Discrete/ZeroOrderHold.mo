within VMT.Control.Discrete;
block ZeroOrderHold "Zero-order hold: sample the input, hold it until the next sample"
  extends P(final k = 1);
  annotation(Documentation(info = "<html><p>A sampled unit gain: at <code>t = startTime + i*Ts</code>, <code>y = u</code>.</p></html>"));
end ZeroOrderHold;
