within VMT;
package Mechanics "One-dimensional mechanics: translational and rotational elements and their coupling"
  annotation(Documentation(info = "<html>
<p>Sign conventions as in Modelica.Mechanics: the potential variable of a flange is the absolute
position <code>s</code> (angle <code>phi</code>) of the cut; the flow variable is the cut force
<code>f</code> (torque <code>tau</code>), positive when it acts on the component, i.e. flows into it.
A connection of flanges states equal positions and a zero sum of the cut forces.</p>
</html>"));
end Mechanics;
