within VMT.Mechanics;
package Rotational "One-dimensional rotational mechanics (angles in rad, torques in N.m)"
  annotation(Documentation(info = "<html>
<p>Flange potential: absolute angle <code>phi</code>; flange flow: cut torque <code>tau</code>,
positive into the component. Compliant elements use <code>phi_rel = flange_b.phi - flange_a.phi</code>
and the torque <code>tau</code> they exert on flange_b (<code>flange_b.tau = tau</code>,
<code>flange_a.tau = -tau</code>).</p>
</html>"));
end Rotational;
