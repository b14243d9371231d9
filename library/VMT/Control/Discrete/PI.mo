within VMT.Control.Discrete;
block PI "Sampled PI controller (backward-Euler integral)"
  extends PartialDiscreteSISO;
  parameter Real k = 1 "proportional gain";
  parameter Units.Time Ti(min = 0) = 1 "integral time (reset time)";
  discrete Real x(start = 0, fixed = true) "integral state, in units of the input";
equation
  when sample(startTime, Ts) then
    x = pre(x) + Ts/Ti*u;
    y = k*(u + x);
  end when;
  annotation(Documentation(info = "<html>
<p>At each sample <code>k</code>: <code>x[k] = x[k-1] + Ts/Ti*u[k]</code>, <code>y[k] = k*(u[k] + x[k])</code>:
the discrete form of <code>k*(1 + 1/(Ti*s))</code> with the backward Euler rule
<code>s = (z - 1)/(Ts*z)</code>.</p>
</html>"));
end PI;
