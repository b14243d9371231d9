model NotchFilter "VMT.Control.Notch fed with a sine at its centre frequency and one an octave below"
  parameter Real f0 = 50 "notch frequency [Hz]";
  parameter Real Dz = 0.02 "numerator damping ratio";
  parameter Real Dp = 0.5 "denominator damping ratio";
  VMT.Control.Notch atCentre(f0 = f0, Dz = Dz, Dp = Dp);
  VMT.Control.Notch below(f0 = 2*f0, Dz = Dz, Dp = Dp);
  output Real u "input sin(2 pi f0 t)";
  output Real y0 "output of the notch at f0";
  output Real y1 "output of the notch at 2 f0";
equation
  u = sin(2*VMT.Constants.pi*f0*time);
  atCentre.u = u;
  below.u = u;
  y0 = atCentre.y;
  y1 = below.y;
  annotation(experiment(StartTime = 0, StopTime = 0.4, Interval = 2e-4, Tolerance = 1e-9));
end NotchFilter;
