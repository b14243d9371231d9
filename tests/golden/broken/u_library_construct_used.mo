// vmtc: flatten -m UsePipe -L flatten/lib
// A model that uses a library class holding a construct outside the subset: the stream variable
// of PartlyLib.Fluid is reported, at its place in the library file, when Pipe instantiates the
// connector; the replaceable in PartlyLib.Inline, which the model does not use, is not
// (flatten/library_partly_supported uses the rest of the library).
model UsePipe
  PartlyLib.Pipe pipe;
end UsePipe;

// Result:
// flatten/lib/PartlyLib/Fluid.mo:5:3: error[U001]: not supported: stream
//  5 |   stream Real h;
//    |   ^~~~~~
// help: VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported
// flatten/lib/PartlyLib/Pipe.mo:3:3: error[I014]: connector 'Fluid' has 2 potential variables but 1 flow variable
//  3 |   Fluid a;
//    |   ^~~~~
// help: a connector needs one flow variable per variable that is neither input, output, parameter, constant nor flow; declare signals input or output (MLS 9.3.1)
// 2 errors found
// exit: 1
// endResult
