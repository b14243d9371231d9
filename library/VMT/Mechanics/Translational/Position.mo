within VMT.Mechanics.Translational;
model Position "Prescribed motion: the flange follows the position signal s_ref exactly"
  Flange_b flange "flange moved along s_ref";
  Control.RealInput s_ref(unit = "m") "reference position of the flange";
equation
  flange.s = s_ref;
  annotation(Documentation(info = "<html><p><code>flange.s = s_ref</code>. Connected to a mass, the index of the model rises: the speed and acceleration of the mass are <code>der(s_ref)</code> and <code>der(der(s_ref))</code>, which index reduction obtains by differentiating the input, so <code>s_ref</code> must be twice differentiable (as the S-curve setpoint is).</p></html>"));
end Position;
