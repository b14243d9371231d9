within VMT.Control;
block LimitedPI "PI controller with feedforward, output limit and back-calculation anti-windup"
  extends PartialPI;
  parameter Real yMax = 1 "upper limit of the output";
  parameter Real yMin = -yMax "lower limit of the output";
  parameter Units.Time Tt(min = 0) = 0.9*Ti "tracking time constant of the anti-windup";
  RealInput u_ff "feedforward signal, added to the controller output before the limit";
  Real yUnlimited "controller output before the limit";
equation
  assert(yMax >= yMin, "LimitedPI: yMax must not be smaller than yMin");
  yUnlimited = k*(u + x) + u_ff;
  y = if yUnlimited > yMax then yMax elseif yUnlimited < yMin then yMin else yUnlimited;
  der(x) = u/Ti + (y - yUnlimited)/(k*Tt);
  annotation(Documentation(info = "<html>
<p><code>yUnlimited = k*(u + x) + u_ff</code>, <code>y = min(max(yUnlimited, yMin), yMax)</code>.</p>
<p>Anti-windup by back-calculation (Astrom and Hagglund, <i>Advanced PID Control</i>, 2006, ch. 3.5):
<code>der(x) = u/Ti + (y - yUnlimited)/(k*Tt)</code>. While the output is within its limits the
correction term is zero and the block is a plain PI controller plus feedforward; in saturation the
integral state is driven back with the time constant <code>Tt</code> (default <code>0.9*Ti</code>, as
<code>Ni = 0.9</code> in Modelica.Blocks.Continuous.LimPID) until the output leaves the limit. Connect
<code>u_ff</code> to a <code>Constant</code> block when no feedforward is used.</p>
</html>"));
end LimitedPI;
