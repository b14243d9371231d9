// vmtc: flatten -m Nowhere.A
// A 'within' clause naming a package that is not loaded (MLS 13.4).
within Nowhere;
model A
  Real x = 1;
end A;

// Result:
// broken/l_within_unknown.mo:3:8: error[L004]: package 'Nowhere' named by 'within' is not found
//  3 | within Nowhere;
//    |        ^~~~~~~
// help: load the library that defines it with -L DIR or MODELICAPATH
// 1 error found
// exit: 1
// endResult
