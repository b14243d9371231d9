within VMT.Control;
connector RealInput = input Real "Connector of a real input signal"
  annotation(Documentation(info = "<html><p><code>input Real</code> as a connector; a block declares its physical unit on the component, e.g. <code>RealInput f(unit = \"N\")</code>.</p></html>"));
