// vmtc: --dump=cpp -m ReinitExpression
// The first argument of reinit() must be a variable (MLS 8.3.6).
model ReinitExpression
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  when x < 0.5 then
    reinit(2 * x, 1);
  end when;
end ReinitExpression;

// Result:
// codegen/reinit_expression.mo:8:12: error[S001]: reinit needs a continuous variable as its first argument, not '2 * x'
//  8 |     reinit(2 * x, 1);
//    |            ^~~~~
// 1 error found
// exit: 1
// endResult
