// vmtc: flatten -m AssignReadOnly
// Assignments to a function input (MLS 12.2: inputs are read-only) and to a parameter in a model's
// algorithm section (MLS 4.5: a parameter's value comes from its declaration equation).
function twice
  input Real x;
  output Real y;
algorithm
  x := 2 * x;
  y := x;
end twice;

model AssignReadOnly
  parameter Real p = 1;
  Real y;
  Real z = twice(time);
algorithm
  p := 2;
  y := p;
end AssignReadOnly;

// Result:
// broken/f_assign_read_only.mo:8:3: error[F017]: 'x' is an input of function 'twice' and cannot be assigned
//  8 |   x := 2 * x;
//    |   ^
// help: inputs are read-only (MLS 12.2); assign a protected copy instead
// broken/f_assign_read_only.mo:17:3: error[F017]: 'p' is a parameter and cannot be assigned
//  17 |   p := 2;
//     |   ^
// help: its value comes from its declaration equation (MLS 4.5)
// 2 errors found
// exit: 1
// endResult
