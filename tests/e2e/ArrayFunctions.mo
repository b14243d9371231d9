model ArrayFunctions
  "Functions with array inputs and outputs: an input sized by its argument (v[:]) with a reduction,
   an array result of fixed size, a result sized by size(v, 1), each against its closed form."
  function norm2
    input Real v[:];
    output Real n;
  algorithm
    n := sqrt(sum(v[i]^2 for i in 1:size(v, 1)));
  end norm2;
  function rotate
    input Real angle;
    input Real v[2];
    output Real w[2];
  algorithm
    w := {cos(angle)*v[1] - sin(angle)*v[2], sin(angle)*v[1] + cos(angle)*v[2]};
  end rotate;
  function scaled
    input Real k;
    input Real v[:];
    output Real w[size(v, 1)];
  algorithm
    for i in 1:size(v, 1) loop
      w[i] := k * v[i];
    end for;
  end scaled;
  Real x[2](each start = 1, each fixed = true);
  Real r = norm2(x);
  Real y[2] = rotate(time, x);
  Real z[2] = scaled(2, x);
equation
  der(x) = -x;
end ArrayFunctions;
