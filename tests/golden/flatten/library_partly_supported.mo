// vmtc: flatten -m UseDecay -L flatten/lib
// A library whose other classes hold constructs outside the subset (a stream connector, a
// replaceable component): they are reported only for models that use those classes, so a model
// using PartlyLib.Decay flattens (MLS 13.4 loads the library; broken/u_library_construct_used
// uses Pipe).
model UseDecay
  PartlyLib.Decay d(k = 3);
end UseDecay;

// Result:
// class UseDecay
//   parameter Real d.k = 3;
//   Real d.x(start = 1, fixed = true);
// equation
//   der(d.x) = -d.k * d.x;
// end UseDecay;
// exit: 0
// endResult
