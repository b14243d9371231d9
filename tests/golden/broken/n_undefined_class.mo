// vmtc: flatten -m UndefinedClass
// A misspelled type name.
model UndefinedClass
  Rael x;
end UndefinedClass;

// Result:
// broken/n_undefined_class.mo:4:3: error[N001]: undefined class 'Rael'
//  4 |   Rael x;
//    |   ^~~~
// help: no class or library of this name is loaded; add the file, or the library with -L DIR or MODELICAPATH
// 1 error found
// exit: 1
// endResult
