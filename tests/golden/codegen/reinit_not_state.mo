// vmtc: --dump=cpp -m ReinitNotState
// reinit() of a variable that is not a state after index reduction cannot be generated.
model ReinitNotState
  Real x(start = 1, fixed = true);
  Real y;
equation
  der(x) = -x;
  y = 2 * x;
  when x < 0.5 then
    reinit(y, 1);
  end when;
end ReinitNotState;

// Result:
// codegen/reinit_not_state.mo:9:8: error[U002]: not supported by code generation yet: reinit of 'y', which is not a state of the reduced system
//  9 |   when x < 0.5 then
//    |        ^~~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
