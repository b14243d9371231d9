// A discrete state machine in when-statements (MLS 11.2.7): at every sample instant count
// advances, on toggles and level doubles when on, else drops by 1, reading level before it is
// assigned, i.e. from pre(level) (MLS 11.1.2). The second section counts the state events of
// x = sin(t): +1 when x rises above 0.5, +10 (elsewhen) when it falls below 0.25. The third is a
// shift register of the counts, an array indexed by a for-iterator: history[1] the new count,
// history[i] the previous history[i - 1].
model AlgorithmStateMachine
  discrete Integer count(start = 0);
  Boolean on(start = false);
  discrete Real level(start = 1);
  Real x(start = 0, fixed = true);
  discrete Integer crossings(start = 0);
  discrete Integer history[3](each start = 0);
algorithm
  when sample(0, 0.1) then
    count := pre(count) + 1;
    on := not pre(on);
    if on then
      level := 2 * level;
    else
      level := level - 1;
    end if;
  end when;
algorithm
  when x > 0.5 then
    crossings := pre(crossings) + 1;
  elsewhen x < 0.25 then
    crossings := pre(crossings) + 10;
  end when;
algorithm
  when sample(0, 0.1) then
    for i in 3:-1:2 loop
      history[i] := pre(history[i - 1]);
    end for;
    history[1] := count;
  end when;
equation
  der(x) = cos(time);
  annotation(experiment(StopTime = 3, Interval = 0.05));
end AlgorithmStateMachine;
