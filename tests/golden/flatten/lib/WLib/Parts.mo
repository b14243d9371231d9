within WLib;
package Parts
  model Spring
    parameter Real c = scale;
    Real s;
    Real f;
  equation
    f = c * s;
  end Spring;
end Parts;
