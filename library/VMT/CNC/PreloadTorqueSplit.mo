within VMT.CNC;
block PreloadTorqueSplit "Two motors on one rack (master-slave): torque distribution with electrical preload and a balancing loop"
  parameter Real distribution(min = 0, max = 1) = 0.5 "share of the torque command given to motor 1 (Fagor TORQDIST)";
  parameter Units.Torque preload(min = 0) = 10 "tension torque: motor 1 pushes with +preload, motor 2 with -preload (Fagor PRELOAD)";
  parameter Real K_balance(unit = "N.m.s/rad", min = 0) = 0 "balancing loop: torque per speed difference of the two motors";
  Control.RealInput tau_ref(unit = "N.m") "torque command of the axis (the velocity loop's output)";
  Control.RealInput w1(unit = "rad/s") "speed of motor 1";
  Control.RealInput w2(unit = "rad/s") "speed of motor 2";
  Control.RealOutput tau1(unit = "N.m") "torque command of motor 1";
  Control.RealOutput tau2(unit = "N.m") "torque command of motor 2";
protected
  Units.Torque balance "balancing torque, taken from motor 1 and given to motor 2";
equation
  balance = K_balance * (w1 - w2);
  tau1 = distribution * tau_ref + preload - balance / 2;
  tau2 = (1 - distribution) * tau_ref - preload + balance / 2;
  annotation(Documentation(info = "<html>
<p>The paper's pre-load loop (fig. 4, the Gepro X axis): both pinions drive the rack, and the
preload puts them in tension against each other, so that each flank stays in contact and the
backlash never opens while <code>|tau_ref|</code> stays below
<code>preload/max(distribution, 1 - distribution)</code>: motor 1's torque stays positive, motor
2's negative, through reversals. The sum <code>tau1 + tau2 = tau_ref</code> is what accelerates the
axis. The balancing loop (<code>K_balance</code>) shifts torque from the faster motor to the slower
one, damping the twist of the two drive trains against each other.</p>
</html>"));
end PreloadTorqueSplit;
