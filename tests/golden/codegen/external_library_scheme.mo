// vmtc: --dump=cpp -m ExternalLibraryScheme
// LibraryDirectory takes file:// and modelica:// URIs (MLS 13.5); others are refused.
model ExternalLibraryScheme
  function cosine
    input Real u;
    output Real y;
  external "C" y = cos(u) annotation(Library = "m", LibraryDirectory = "https://example.org/lib");
  end cosine;
  Real x(start = 0, fixed = true);
equation
  der(x) = cosine(time);
end ExternalLibraryScheme;

// Result:
// codegen/external_library_scheme.mo:11:3: error[U002]: not supported by code generation yet: LibraryDirectory "https://example.org/lib" (file:// and modelica:// URIs only)
//  11 |   der(x) = cosine(time);
//     |   ^~~~~~~~~~~~~~~~~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
