within VMT.Mechanics;
package Translational "One-dimensional translational mechanics (positions in m, forces in N)"
  annotation(Documentation(info = "<html>
<p>Flange potential: absolute position <code>s</code>; flange flow: cut force <code>f</code>,
positive into the component. Compliant elements use <code>s_rel = flange_b.s - flange_a.s</code> and
the force <code>f</code> they exert on flange_b (<code>flange_b.f = f</code>, <code>flange_a.f = -f</code>),
so a stretched spring (<code>s_rel &gt; s_rel0</code>) has <code>f &gt; 0</code>.</p>
</html>"));
end Translational;
