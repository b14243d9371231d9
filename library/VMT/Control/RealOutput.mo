within VMT.Control;
connector RealOutput = output Real "Connector of a real output signal";
