within VMT.Mechanics.Translational;
model Mass "Sliding mass without friction"
  parameter Units.Mass m(min = 0) = 1 "mass";
  parameter StateSelect stateSelect = StateSelect.default "priority of s and v as states";
  extends PartialRigid(s(start = 0, stateSelect = stateSelect));
  Units.Velocity v(start = 0, stateSelect = stateSelect) "absolute velocity";
  Units.Acceleration a(start = 0) "absolute acceleration";
equation
  v = der(s);
  a = der(v);
  m*a = flange_a.f + flange_b.f;
  annotation(Documentation(info = "<html><p>Newton's law <code>m*der(v) = flange_a.f + flange_b.f</code>, the sum of the cut forces acting on the mass. Initial conditions are set by modifiers, e.g. <code>Mass mass(s(start = 0.1, fixed = true), v(fixed = true))</code>.</p></html>"));
end Mass;
