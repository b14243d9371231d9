within VMT;
package CNC "CNC functions of one axis: setpoint generation, cascade position control, position measurement"
  annotation(Documentation(info = "<html>
<p>The CNC side of a feed drive as in the VMT paper (Twin-Control, sect. 2.3): a jerk-limited
setpoint generator (the interpolator of a single-axis move), the cascade axis controller with
sampled position loop, velocity loop and feedforward, and the linear scale (ruler) that measures
the axis position between two frames.</p>
</html>"));
end CNC;
