within VMT.Mechanics.Translational;
model Fixed "Flange fixed in the inertial frame at position s0"
  parameter Units.Position s0 = 0 "position of the fixed flange";
  Flange_b flange "fixed flange";
equation
  flange.s = s0;
  annotation(Documentation(info = "<html><p><code>flange.s = s0</code>; the reaction force is whatever the connected components need.</p></html>"));
end Fixed;
