// vmtc: flatten -m ReinitInAlgorithm
// reinit() in an algorithm section (MLS 8.3.6: only in the body of a when-equation, not in an
// algorithm section, also not inside a when-statement).
model ReinitInAlgorithm
  Real v(start = 1, fixed = true);
  discrete Integer n(start = 0);
algorithm
  when v < 0.5 then
    n := pre(n) + 1;
    reinit(v, 1);
  end when;
equation
  der(v) = -1;
end ReinitInAlgorithm;

// Result:
// broken/f_reinit_in_algorithm.mo:10:5: error[F015]: reinit() cannot be used in an algorithm section
//  10 |     reinit(v, 1);
//     |     ^~~~~~~~~~~~
// help: reinit belongs in a when-equation (MLS 8.3.6); assign the state's new value there
// 1 error found
// exit: 1
// endResult
