// vmtc: flatten -m NestedWhen
// A when-equation inside another when-equation (MLS 8.3.5.2: when-equations cannot be nested).
model NestedWhen
  discrete Real a(start = 0, fixed = true);
equation
  when time > 1 then
    when time > 2 then
      a = 1;
    end when;
  end when;
end NestedWhen;

// Result:
// broken/f_when_nested.mo:7:5: error[F013]: when-equations cannot be nested
//  7 |     when time > 2 then
//    |     ^
// help: combine the conditions in one when-equation, e.g. 'when a and b then' (MLS 8.3.5.2)
// 1 error found
// exit: 1
// endResult
