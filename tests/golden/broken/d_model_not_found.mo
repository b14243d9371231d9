// vmtc: flatten -m NoSuchModel
// -m names a model that is not defined.
model SomeModel
  Real x = 1;
end SomeModel;

// Result:
// vmtc: error[D002]: model 'NoSuchModel' not found: undefined class 'NoSuchModel'
// help: no class or library of this name is loaded; add the file, or the library with -L DIR or MODELICAPATH
// 1 error found
// exit: 1
// endResult
