// vmtc: --dump=blt -m AlgorithmArrays
// Arrays in an algorithm section: assigning y[i] makes all of y outputs (MLS 11.1.2), one per
// element. The for-statements index arrays with their iterators, so vmtc evaluates their ranges
// (1:n with n = 3, 1:size(y, 1) - 1) and unrolls them: every element then has literal
// subscripts, y[j + 1] included, and the inputs are the elements of p the statements read (and
// the constant m). total is assigned first, so it needs no start value.
model AlgorithmArrays
  parameter Integer n = 3;
  constant Integer m = 2;
  parameter Real p[n] = {1, 2, 3};
  Real y[n];
  Real total;
algorithm
  total := 0;
  for i in 1:n loop
    y[i] := p[i] * time;
    total := total + y[i];
  end for;
  for j in 1:size(y, 1) - 1 loop
    total := total + y[j + 1] * m;
  end for;
end AlgorithmArrays;

// Result:
// blt of AlgorithmArrays: 4 blocks
//   1: total := AlgorithmArrays$algorithm1(p[1], time, p[2], p[3], m)  // line 13
//   2: y[1] := AlgorithmArrays$algorithm1$output2(p[1], time, p[2], p[3], m)  // line 13
//   3: y[2] := AlgorithmArrays$algorithm1$output3(p[1], time, p[2], p[3], m)  // line 13
//   4: y[3] := AlgorithmArrays$algorithm1$output4(p[1], time, p[2], p[3], m)  // line 13
// exit: 0
// endResult
