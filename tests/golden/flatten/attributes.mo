// vmtc: flatten -m Attributes
// The attributes of the predefined types (MLS 4.8): Real has quantity, unit, displayUnit, min,
// max, start, fixed, nominal, stateSelect; Integer and Boolean have start, fixed, min, max.
model Attributes
  Real x(quantity = "Angle", unit = "rad", displayUnit = "deg", min = -3.2, max = 3.2, start = 0.1,
         fixed = true, nominal = 1, stateSelect = StateSelect.prefer);
  Integer n(min = 0, max = 10, start = 2, fixed = true);
  Boolean b(start = false);
equation
  der(x) = 1;
  when x > 1 then
    n = pre(n) + 1;
    b = true;
  end when;
end Attributes;

// Result:
// class Attributes
//   Real x(quantity = "Angle", unit = "rad", displayUnit = "deg", min = -3.2, max = 3.2, start = 0.1, fixed = true, nominal = 1, stateSelect = StateSelect.prefer);
//   Integer n(min = 0, max = 10, start = 2, fixed = true);
//   Boolean b(start = false);
// equation
//   der(x) = 1;
//   when x > 1 then
//     n = pre(n) + 1;
//     b = true;
//   end when;
// end Attributes;
// exit: 0
// endResult
