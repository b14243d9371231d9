within;
package VMT "Virtual machine tool library: mechanics, drives, control and CNC models of machine axes"
  annotation(version = "0.1.0",
    Documentation(info = "<html>
<p>VMT models the feed drives of milling machines as one-dimensional mechatronic systems:
translational and rotational mechanics, motors and transmissions, continuous and sampled control
blocks, and CNC functions (setpoint generation, cascade axis control, linear scales).</p>
<p>Conventions follow the Modelica Standard Library: a flange carries the absolute position
(or angle) as potential variable and the cut force (or torque) as flow variable, positive when
it flows into the component. All physical variables use the SI types of <code>VMT.Units</code>.
See <code>docs/library.md</code> in the VMT repository.</p>
</html>"));
end VMT;
