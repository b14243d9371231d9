within Library.Examples;
encapsulated package P "nested classes"
  import Modelica.Units.SI;
  import M = Modelica.Math;
  import Modelica.Constants.*;
  import A.{B, C};
  connector Pin
    Real v;
    flow Real i;
  end Pin;
  partial model TwoPin
    Pin p, n;
  protected
    Real v = p.v - n.v;
  public
    Real i;
  equation
    0 = p.i + n.i;
    i = p.i;
  end TwoPin;
end P;
