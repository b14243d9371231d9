within VMT.Control;
partial block SI2SO "Base of blocks with two input signals and one output signal"
  extends SO;
  RealInput u1 "first input signal";
  RealInput u2 "second input signal";
  annotation(Documentation(info = "<html><p>Declares the inputs <code>u1</code>, <code>u2</code> and the output <code>y</code>.</p></html>"));
end SI2SO;
