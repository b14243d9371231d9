// vmtc: flatten -m PartialModel
// A partial model named as the model to flatten.
partial model PartialModel
  Real x;
end PartialModel;

// Result:
// broken/i_partial_model.mo:3:15: error[I003]: 'PartialModel' is partial and cannot be simulated
//  3 | partial model PartialModel
//    |               ^~~~~~~~~~~~
// help: name a non-partial model that extends it
// 1 error found
// exit: 1
// endResult
