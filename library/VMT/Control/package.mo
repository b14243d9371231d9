within VMT;
package Control "Signal blocks: sources, gains, filters and controllers (continuous and sampled)"
  annotation(Documentation(info = "<html>
<p>Blocks exchange signals through the connectors <code>RealInput</code> and <code>RealOutput</code>
(<code>input Real</code> and <code>output Real</code>). Signals carry no unit by themselves; a block that
handles a physical signal states its unit on the declaration. <code>Discrete</code> holds the sampled
counterparts, written with <code>when sample(startTime, Ts)</code>.</p>
</html>"));
end Control;
