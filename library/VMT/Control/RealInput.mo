within VMT.Control;
connector RealInput = input Real "Connector of a real input signal";
