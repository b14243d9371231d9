within VMT.Mechanics.Rotational;
model Inertia "Rotating rigid body (moment of inertia about the axis)"
  parameter Units.MomentOfInertia J(min = 0) = 1 "moment of inertia";
  parameter StateSelect stateSelect = StateSelect.default "priority of phi and w as states";
  extends PartialRigid(phi(start = 0, stateSelect = stateSelect));
  Units.AngularVelocity w(start = 0, stateSelect = stateSelect) "absolute angular velocity";
  Units.AngularAcceleration a(start = 0) "absolute angular acceleration";
equation
  w = der(phi);
  a = der(w);
  J*a = flange_a.tau + flange_b.tau;
  annotation(Documentation(info = "<html><p>Euler's law <code>J*der(w) = flange_a.tau + flange_b.tau</code>.</p></html>"));
end Inertia;
