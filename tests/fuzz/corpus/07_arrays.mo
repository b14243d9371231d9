model Arrays
  parameter Integer n = 3;
  Real[n] x = {i*2 for i in 1:n};
  Real A[2, 2] = [1, 2; 3, 4];
  Real s = sum(x[i] for i in 1:n);
  Real last = x[end] + x[end - 1] + A[1, :] * A[:, end];
  Real e = 1.5e-3 + .5 + 2. + 1.E3 - 9223372036854775808;
  Real m[3] = x .* x ./ 2 .+ 1 .- x .^ 2;
  Boolean b = (1 <= 2) or (3 <> 4) and (5 == 5) or not (6 > 7) or 8 >= 9;
end Arrays;
