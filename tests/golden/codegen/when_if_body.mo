// vmtc: --dump=cpp -m WhenIfBody
// Only `v = expression`, reinit and terminate are generated inside when-equations so far.
model WhenIfBody
  Real x(start = 0, fixed = true);
  discrete Real a(start = 0);
equation
  der(x) = 1;
  when x > 1 then
    if x > 2 then
      a = 1;
    else
      a = 2;
    end if;
  end when;
end WhenIfBody;

// Result:
// codegen/when_if_body.mo:9:5: error[U002]: not supported by code generation yet: the when-equation a = 2 (only v = expression, solved for v outside algebraic loops)
//  9 |     if x > 2 then
//    |     ^
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
