// vmtc: flatten -m IfEvents
// if-equations whose conditions call initial(), sample() or a user function are not parameter
// expressions: they stay in the flat model with all branches (MLS 8.3.4; was B12).
function f
  input Real u;
  output Real y;
algorithm
  y := 2 * u;
end f;
model IfEvents
  Real x;
  Real z;
  Real w;
equation
  if initial() then
    x = 0;
  else
    x = 1;
  end if;
  if sample(0, 1) then
    z = 0;
  else
    z = 1;
  end if;
  if f(time) > 1 then
    w = 0;
  else
    w = 1;
  end if;
end IfEvents;

// Result:
// function f
//   input Real u;
//   output Real y;
// algorithm
//   y := 2 * u;
// end f;
//
// class IfEvents
//   Real x;
//   Real z;
//   Real w;
// equation
//   if initial() then
//     x = 0;
//   else
//     x = 1;
//   end if;
//   if sample(0, 1) then
//     z = 0;
//   else
//     z = 1;
//   end if;
//   if f(time) > 1 then
//     w = 0;
//   else
//     w = 1;
//   end if;
// end IfEvents;
// exit: 0
// endResult
