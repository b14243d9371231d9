// vmtc: flatten -m BuiltinEvents
// The event-related built-ins: pre, edge, change, initial, terminal, sample, noEvent, smooth.
model BuiltinEvents
  Boolean b = time > 0.5;
  Integer n(start = 0);
  Real y;
  Real s;
  Boolean e1;
  Boolean e2;
equation
  e1 = edge(b);
  e2 = change(b);
  when {sample(0, 0.1), initial()} then
    n = pre(n) + 1;
  end when;
  y = noEvent(if time > 1 then 1 else 0);
  s = smooth(1, if time > 1 then (time - 1) ^ 2 else 0);
  when terminal() then
    assert(n > 0, "no samples");
  end when;
end BuiltinEvents;

// Result:
// class BuiltinEvents
//   Boolean b = time > 0.5;
//   Integer n(start = 0);
//   Real y;
//   Real s;
//   Boolean e1;
//   Boolean e2;
// equation
//   e1 = edge(b);
//   e2 = change(b);
//   when {sample(0, 0.1), initial()} then
//     n = pre(n) + 1;
//   end when;
//   y = noEvent(if time > 1 then 1 else 0);
//   s = smooth(1, if time > 1 then (time - 1) ^ 2 else 0);
//   when terminal() then
//     assert(n > 0, "no samples");
//   end when;
// end BuiltinEvents;
// exit: 0
// endResult
