// vmtc: --dump=cpp -m ExternalLibraryDirectory
// A modelica:// LibraryDirectory naming a package that is not loaded cannot be resolved (MLS 13.5).
model ExternalLibraryDirectory
  function cosine
    input Real u;
    output Real y;
  external "C" y = cos(u) annotation(Library = "m", LibraryDirectory = "modelica://Missing/Resources/Library");
  end cosine;
  Real x(start = 0, fixed = true);
equation
  der(x) = cosine(time);
end ExternalLibraryDirectory;

// Result:
// codegen/external_library_directory.mo:11:3: error[U002]: not supported by code generation yet: LibraryDirectory "modelica://Missing/Resources/Library": the package 'Missing' is not loaded
//  11 |   der(x) = cosine(time);
//     |   ^~~~~~~~~~~~~~~~~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
