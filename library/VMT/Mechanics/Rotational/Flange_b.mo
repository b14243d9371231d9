within VMT.Mechanics.Rotational;
connector Flange_b "Rotational flange (driven side, empty disc in the MSL icons)"
  Units.Angle phi "absolute rotation angle of the flange";
  flow Units.Torque tau "cut torque, positive into the component";
  annotation(Documentation(info = "<html><p>Potential <code>phi</code>, flow <code>tau</code>. Flange_a and Flange_b are identical; the names tell the two ends apart.</p></html>"));
end Flange_b;
