// vmtc: flatten -m EnumerationUse
// An enumeration type: parameters with literal values, comparison, and its declaration listed in
// the flat model (MLS 4.9.5).
type Mode = enumeration(off "switched off", slow, fast);

model EnumerationUse
  parameter Mode m = Mode.slow;
  Mode state(start = Mode.off);
  Real y;
equation
  y = if m == Mode.fast then 2 else 1;
  when time > 1 then
    state = Mode.fast;
  end when;
end EnumerationUse;

// Result:
// type Mode = enumeration(off "switched off", slow, fast);
//
// class EnumerationUse
//   parameter Mode m = Mode.slow;
//   Mode state(start = Mode.off);
//   Real y;
// equation
//   y = if m == Mode.fast then 2 else 1;
//   when time > 1 then
//     state = Mode.fast;
//   end when;
// end EnumerationUse;
// exit: 0
// endResult
