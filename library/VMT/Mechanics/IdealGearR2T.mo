within VMT.Mechanics;
model IdealGearR2T "Ideal, backlash-free conversion of rotation into translation"
  parameter Units.AnglePerTranslation ratio = 1 "angle of flangeR per translation of flangeT";
  Rotational.Flange_a flangeR "rotational flange (driving shaft)";
  Translational.Flange_b flangeT "translational flange (driven part)";
equation
  flangeR.phi = ratio*flangeT.s;
  0 = ratio*flangeR.tau + flangeT.f;
  annotation(Documentation(info = "<html>
<p><code>flangeR.phi = ratio*flangeT.s</code>, <code>0 = ratio*flangeR.tau + flangeT.f</code>: no mass,
no losses, the power <code>flangeR.tau*w + flangeT.f*v</code> flowing in is zero. The housing is
the inertial frame (no support flange). Same equations as Modelica.Mechanics.Rotational.Components.IdealGearR2T.</p>
</html>"));
end IdealGearR2T;
