within VMT.Drives;
model LinearMotor "Linear motor: force between the primary (coils) and the secondary (magnets)"
  parameter Units.ForceConstant kF(min = 0) = 100 "force constant";
  parameter Units.Force F_max(min = 0) = 5000 "force limit (peak force)";
  extends PartialMotor(final k = kF, final effortMax = F_max);
  Mechanics.Translational.Flange_a secondary "secondary part (magnet track), usually on the fixed frame";
  Mechanics.Translational.Flange_b primary "primary part (coil assembly), usually on the moving slide";
  Units.Force F "force on the primary in the direction of positive s (the secondary gets -F)";
equation
  F = effortLimit.y;
  primary.f = -F;
  secondary.f = F;
  annotation(Documentation(info = "<html>
<p>The motor pushes the primary with <code>F</code> and the secondary with the reaction <code>-F</code>
(<code>primary.f = -F</code>, <code>secondary.f = F</code>: the cut forces of a force source on each
side), <code>F = limit(kF*i)</code>. A positive command moves a free primary towards positive s,
the common machine tool layout of moving coils on the slide and a magnet track on the bed. No force
ripple, cogging or magnetic attraction.</p>
</html>"));
end LinearMotor;
