// vmtc: flatten -m FunctionOperator
// der() and a when-statement in a function (MLS 12.2: a function does not call der, pre, sample,
// reinit and the other event operators, and contains no when-statements).
function rate
  input Real x;
  output Real y;
algorithm
  y := der(x);
  when x > 1 then
    y := 0;
  end when;
end rate;

model FunctionOperator
  Real y = rate(time);
end FunctionOperator;

// Result:
// broken/f_function_operator.mo:8:8: error[F016]: 'der' cannot be used in function 'rate'
//  8 |   y := der(x);
//    |        ^~~~~~
// help: a function computes its outputs from its inputs alone; der, pre, sample, reinit and the other event and time operators belong in models (MLS 12.2)
// broken/f_function_operator.mo:9:3: error[F016]: function 'rate' cannot contain a when-statement
//  9 |   when x > 1 then
//    |   ^
// help: events belong in models; compute the value in the model's when-equation (MLS 12.2)
// 2 errors found
// exit: 1
// endResult
