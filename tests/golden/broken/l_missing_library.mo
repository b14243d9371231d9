// vmtc: flatten -m MissingLibrary
// An import of a library that is not on the library path (L002); the use of the imported name
// then fails too (a cascade noted in BUGS.md B10).
model MissingLibrary
  import Modelica.Units.SI;
  SI.Length l = 1;
end MissingLibrary;

// Result:
// broken/l_missing_library.mo:5:10: error[L002]: library 'Modelica' not found
//  5 |   import Modelica.Units.SI;
//    |          ^~~~~~~~~~~~~~~~~
// help: searched the bundled library; add its directory with -L DIR or to MODELICAPATH
// broken/l_missing_library.mo:6:3: error[N001]: undefined class 'SI.Length'
//  6 |   SI.Length l = 1;
//    |   ^~~~~~~~~
// help: no class or library of this name is loaded; add the file, or the library with -L DIR or MODELICAPATH
// 2 errors found
// exit: 1
// endResult
