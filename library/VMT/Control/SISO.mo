within VMT.Control;
partial block SISO "Base of blocks with one input and one output signal"
  extends SO;
  RealInput u "input signal";
  annotation(Documentation(info = "<html><p>Declares the input <code>u</code> and the output <code>y</code>.</p></html>"));
end SISO;
