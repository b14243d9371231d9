within VMT.Control;
connector RealOutput = output Real "Connector of a real output signal"
  annotation(Documentation(info = "<html><p><code>output Real</code> as a connector; a block declares its physical unit on the component, e.g. <code>RealOutput s(unit = \"m\")</code>.</p></html>"));
