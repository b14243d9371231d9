// vmtc: flatten -m FunctionExternal
// External "C" functions: a default mapping, an explicit call with output, Library and Include
// annotations (MLS 12.9).
function cSin
  input Real x;
  output Real y;
external "C" y = sin(x) annotation(Include = "#include <math.h>", Library = "m");
end cSin;

function scaled
  input Real x;
  input Real k;
  output Real y;
external "C" annotation(Library = {"scale", "m"}, IncludeDirectory = "modelica://Lib/Resources/Include");
end scaled;

model FunctionExternal
  Real a = cSin(time);
  Real b = scaled(time, 2);
end FunctionExternal;

// Result:
// function cSin
//   input Real x;
//   output Real y;
// external "C" y = sin(x) annotation(Include = "#include <math.h>", Library = "m");
// end cSin;
//
// function scaled
//   input Real x;
//   input Real k;
//   output Real y;
// external "C" annotation(Library = {"scale", "m"}, IncludeDirectory = "modelica://Lib/Resources/Include");
// end scaled;
//
// class FunctionExternal
//   Real a = cSin(time);
//   Real b = scaled(time, 2);
// end FunctionExternal;
// exit: 0
// endResult
