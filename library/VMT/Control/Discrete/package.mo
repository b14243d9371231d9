within VMT.Control;
package Discrete "Sampled blocks: the input is read and the output updated at the instants startTime + i*Ts"
  annotation(Documentation(info = "<html>
<p>Each block samples its input with the classic <code>sample(startTime, Ts)</code> of Modelica 3
and holds its output between the samples (zero-order hold), as the cyclic tasks of a CNC do. The
outputs are discrete-time variables with <code>fixed = true</code> start values, which is their
value before the first sample.</p>
</html>"));
end Discrete;
