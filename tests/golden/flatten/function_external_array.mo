// vmtc: flatten -m Ex2
// An external function with an array input of unknown size (x[:]) passing size(x, 1) to C.
function vsum
  input Real x[:];
  output Real y;
external "C" y = vsum_c(x, size(x, 1)) annotation(Include = "double vsum_c(const double*, int);");
end vsum;
model Ex2
  Real y = vsum({1, 2, time});
end Ex2;

// Result:
// function vsum
//   input Real x[:];
//   output Real y;
// external "C" y = vsum_c(x, size(x, 1)) annotation(Include = "double vsum_c(const double*, int);");
// end vsum;
//
// class Ex2
//   Real y = vsum({1, 2, time});
// end Ex2;
// exit: 0
// endResult
