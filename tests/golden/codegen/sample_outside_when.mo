// vmtc: --dump=cpp -m SampleOutsideWhen
// sample() is only generated as (part of) a when-condition.
model SampleOutsideWhen
  Real x(start = 0, fixed = true);
equation
  der(x) = if sample(0, 0.1) then 1 else 0;
end SampleOutsideWhen;

// Result:
// codegen/sample_outside_when.mo:6:3: error[U002]: not supported by code generation yet: sample() outside when-conditions
//  6 |   der(x) = if sample(0, 0.1) then 1 else 0;
//    |   ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
