within VMT.Control;
block Constant "Constant output signal"
  extends SO;
  parameter Real k = 0 "value of the output";
equation
  y = k;
  annotation(Documentation(info = "<html><p><code>y = k</code>.</p></html>"));
end Constant;
