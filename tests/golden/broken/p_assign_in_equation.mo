// vmtc: flatten -m AssignInEquation
// ':=' in an equation section.
model AssignInEquation
  Real x;
equation
  x := 1;
end AssignInEquation;

// Result:
// broken/p_assign_in_equation.mo:6:5: error[P001]: syntax error: unexpected ':=', expected '=', '(', '[', '.', ':', ...
//  6 |   x := 1;
//    |     ^~
// help: use '=' in equation sections
// 1 error found
// exit: 1
// endResult
