within VMT.Drives;
model BallScrew "Ball screw with torsional compliance of the shaft and axial compliance of screw, nut and bearings"
  parameter Units.Length lead(min = 0) = 0.02 "lead: axial travel of the nut per revolution of the screw";
  parameter Units.RotationalSpringConstant c_torsion(min = 0) = 1e4 "torsional stiffness of the screw shaft";
  parameter Units.RotationalDampingConstant d_torsion(min = 0) = 1 "torsional damping of the screw shaft";
  parameter Units.TranslationalSpringConstant c_axial(min = 0) = 2e8 "axial stiffness of screw, nut and bearings in series";
  parameter Units.TranslationalDampingConstant d_axial(min = 0) = 2e3 "axial damping";
  Mechanics.Rotational.Flange_a flangeR "screw shaft, driven by the motor or the coupling";
  Mechanics.Translational.Flange_b flangeT "nut, carrying the table";
  Mechanics.Rotational.SpringDamper shaftTorsion(final c = c_torsion, final d = d_torsion) "torsion of the screw shaft";
  Mechanics.IdealGearR2T screw(final ratio = 2*Constants.pi/lead) "ideal screw: 2*pi rad per lead";
  Mechanics.Translational.SpringDamper axialCompliance(final c = c_axial, final d = d_axial) "axial compliance";
equation
  connect(flangeR, shaftTorsion.flange_a);
  connect(shaftTorsion.flange_b, screw.flangeR);
  connect(screw.flangeT, axialCompliance.flange_a);
  connect(axialCompliance.flange_b, flangeT);
  annotation(Documentation(info = "<html>
<p>flangeR &rarr; torsional spring-damper &rarr; ideal screw (<code>s = lead/(2*pi)*phi</code>,
<code>tau + lead/(2*pi)*f = 0</code>) &rarr; axial spring-damper &rarr; flangeT. Massless; the screw
inertia is added by the user on the shaft side. No friction, no backlash (preloaded nut).</p>
</html>"));
end BallScrew;
