// vmtc: flatten -m T
// A function with an array input and an array output, sliced inside the algorithm.
function s3
  input Real x[3];
  output Real y[2];
algorithm
  y := x[1:2];
end s3;
model T
  Real c[2] = s3({1,2,3});
end T;

// Result:
// function s3
//   input Real x[3];
//   output Real y[2];
// algorithm
//   y := x[1:2];
// end s3;
//
// class T
//   Real c[2] = s3({1, 2, 3});
// end T;
// exit: 0
// endResult
