within VMT.Mechanics.Translational;
connector Flange_a "Translational flange (left, filled square in the MSL icons)"
  Units.Position s "absolute position of the flange";
  flow Units.Force f "cut force, positive into the component";
  annotation(Documentation(info = "<html><p>Potential <code>s</code>, flow <code>f</code>. Flange_a and Flange_b are identical; the names tell the two ends apart.</p></html>"));
end Flange_a;
