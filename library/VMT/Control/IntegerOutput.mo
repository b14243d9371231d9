within VMT.Control;
connector IntegerOutput = output Integer "Connector of an integer output signal"
  annotation(Documentation(info = "<html><p><code>output Integer</code> as a connector (e.g. a tool number).</p></html>"));
