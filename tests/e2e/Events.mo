// Events of every kind in one model: an if-expression with a state event (x stops at 1), a
// when/elsewhen pair (a time-valued relation, then a state relation), initial(), a warning-level
// assertion, terminate(), and terminal() after it.
model Events
  Real x(start = 0, fixed = true);
  Integer mode(start = 0) "1 from t = 0.5, 2 once x reaches 1";
  discrete Real startedAt(start = -1) "time of the initial event";
  discrete Real reachedAt(start = -1) "time x reached 1";
  discrete Real endedAt(start = -1) "time of the terminal event";
equation
  der(x) = if x < 1 then 1 else 0;
  when time >= 0.5 then
    mode = 1;
  elsewhen x >= 1 then
    mode = 2;
  end when;
  when initial() then
    startedAt = time;
  end when;
  when x >= 1 then
    reachedAt = time;
  end when;
  when time >= 1.5 then
    terminate("the move is over");
  end when;
  when terminal() then
    endedAt = time;
  end when;
  assert(x < 0.9, "x passed 0.9", AssertionLevel.warning);
  annotation(experiment(StopTime = 2, Interval = 0.1, Tolerance = 1e-8));
end Events;
