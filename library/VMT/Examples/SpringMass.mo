within VMT.Examples;
model SpringMass "Damped free oscillation of a mass on a spring, released from a displaced position"
  Mechanics.Translational.Fixed ground "inertial frame";
  Mechanics.Translational.SpringDamper suspension(c = 1e4, d = 20, s_rel(start = 0.01, fixed = true), v_rel(start = 0, fixed = true))
    "spring and damper between ground and mass, stretched by 10 mm at the start (the relative states carry the initial conditions)";
  Mechanics.Translational.Mass body(m = 1) "mass, released 10 mm from equilibrium (ground at 0: body.s = suspension.s_rel)";
  Mechanics.Translational.PositionSensor positionSensor "position of the mass";
equation
  connect(ground.flange, suspension.flange_a);
  connect(suspension.flange_b, body.flange_a);
  connect(body.flange_b, positionSensor.flange);
  annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-4),
    Documentation(info = "<html><p>Natural frequency <code>sqrt(c/m)/(2*pi) = 15.9 Hz</code>, damping ratio <code>d/(2*sqrt(c*m)) = 0.1</code>: the amplitude decays to 1/e within about 0.1 s.</p></html>"));
end SpringMass;
