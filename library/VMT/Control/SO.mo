within VMT.Control;
partial block SO "Base of blocks with one output signal"
  RealOutput y "output signal";
  annotation(Documentation(info = "<html><p>Declares the output <code>y</code> of sources and of single-output blocks.</p></html>"));
end SO;
