// vmtc: flatten -m WhenEquationForm
// An equation in a when-equation that does not assign a variable, der(x) = 2 (MLS 8.3.5.2: only
// v = expr, (a, b) = f(..), assert, terminate, reinit and for/if-equations of these).
model WhenEquationForm
  Real x(start = 0, fixed = true);
equation
  when time > 1 then
    der(x) = 2;
  end when;
  der(x) = 1;
end WhenEquationForm;

// Result:
// broken/f_when_equation_form.mo:8:5: error[F018]: an equation in a when-equation must assign a variable: 'v = expression'
//  8 |     der(x) = 2;
//    |     ^~~~~~
// help: write the variable alone on the left-hand side, or a call (a, b) = f(...) (MLS 8.3.5.2)
// 1 error found
// exit: 1
// endResult
