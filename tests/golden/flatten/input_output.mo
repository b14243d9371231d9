// vmtc: flatten -m InputOutput
// Top-level input and output variables keep their prefixes; arrays of inputs too.
model InputOutput
  input Real u[2];
  input Boolean on;
  output Real y;
equation
  y = if on then u[1] + u[2] else 0;
end InputOutput;

// Result:
// class InputOutput
//   input Real u[2];
//   input Boolean on;
//   output Real y;
// equation
//   y = if on then u[1] + u[2] else 0;
// end InputOutput;
// exit: 0
// endResult
