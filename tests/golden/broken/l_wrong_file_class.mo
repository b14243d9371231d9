// vmtc: flatten -m WrongFileClass -L broken/lib
// A library file BadLib/Part.mo that defines 'Other' instead of 'Part' (MLS 13.4.2).
model WrongFileClass
  BadLib.Part p;
end WrongFileClass;

// Result:
// broken/lib/BadLib/Part.mo:2:7: error[L003]: file 'broken/lib/BadLib/Part.mo' must define exactly the class 'Part'
//  2 | model Other
//    |       ^~~~~
// help: a library file holds one class named after the file (MLS 13.4.2)
// broken/l_wrong_file_class.mo:4:3: error[N001]: 'BadLib' has no class named 'Part'
//  4 |   BadLib.Part p;
//    |   ^~~~~~~~~~~
// help: check the spelling and the library path
// 2 errors found
// exit: 1
// endResult
