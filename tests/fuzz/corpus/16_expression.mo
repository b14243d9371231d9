if a > b then -a^2 + f(x, n = 2) * {1, 2}[1] else [a, b; c, d] .* 3:2:10
