// vmtc: flatten -m WhenInInitial
// A when-equation in an initial equation section (MLS 8.3.5.2).
model WhenInInitial
  discrete Real a;
initial equation
  when time > 1 then
    a = 1;
  end when;
equation
  when time > 2 then
    a = 2;
  end when;
end WhenInInitial;

// Result:
// broken/f_when_in_initial.mo:6:3: error[F014]: a when-equation cannot be in an initial equation section
//  6 |   when time > 1 then
//    |   ^
// help: initial equations hold at the start only; move it to an equation section (MLS 8.3.5.2)
// 1 error found
// exit: 1
// endResult
