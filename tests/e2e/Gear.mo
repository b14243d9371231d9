// Two inertias rigidly coupled by an ideal gear (phi1 = ratio * phi2), a constant torque on the
// first: an index-3 DAE that index reduction must turn into one mechanical degree of freedom.
model Gear
  parameter Real J1 = 1, J2 = 2, ratio = 3, T = 1;
  Real phi1, w1, phi2(start = 0), w2(start = 0), tau;
equation
  der(phi1) = w1;
  der(phi2) = w2;
  J1 * der(w1) = T - tau;
  J2 * der(w2) = ratio * tau;
  phi1 = ratio * phi2;
  annotation(experiment(StopTime = 2, Interval = 0.01, Tolerance = 1e-8));
end Gear;
