model Init
  Real x, y;
initial equation
  x = 1;
initial algorithm
  y := 2;
equation
  der(x) = y;
  (a, , b) = f(x);
  der(y) = -x;
algorithm
  when sample(0, 0.1) then
    z := pre(z) + 1;
  end when;
end Init;
