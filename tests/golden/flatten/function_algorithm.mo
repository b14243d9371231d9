// vmtc: flatten -m FunctionAlgorithm
// A function with protected locals and an algorithm with if/elseif/else, for, while and return
// (MLS 11.2, 12.2). (The array-input variant is function_array_input.mo.)
function clampSum
  input Real x;
  input Integer n;
  input Real limit;
  output Real s;
protected
  Integer k;
algorithm
  s := 0;
  for i in 1:n loop
    s := s + x / i;
  end for;
  k := 0;
  while s > limit loop
    s := s - limit;
    k := k + 1;
  end while;
  if k > 10 then
    s := 0;
    return;
  elseif k > 5 then
    s := -s;
  else
    s := s;
  end if;
end clampSum;

model FunctionAlgorithm
  Real y = clampSum(time, 3, 2);
end FunctionAlgorithm;

// Result:
// function clampSum
//   input Real x;
//   input Integer n;
//   input Real limit;
//   output Real s;
// protected
//   Integer k;
// algorithm
//   s := 0;
//   for i in 1:n loop
//     s := s + x / i;
//   end for;
//   k := 0;
//   while s > limit loop
//     s := s - limit;
//     k := k + 1;
//   end while;
//   if k > 10 then
//     s := 0;
//     return;
//   elseif k > 5 then
//     s := -s;
//   else
//     s := s;
//   end if;
// end clampSum;
//
// class FunctionAlgorithm
//   Real y = clampSum(time, 3, 2);
// end FunctionAlgorithm;
// exit: 0
// endResult
