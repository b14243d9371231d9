// vmtc: --dump=layout -m LayoutMix
// The solver-vector layout: the state x in y[0] with der(x) in yp[0]; the loop a = b + sin(time),
// b = 2 c - 1, c = a^2/4 + 0.1 torn, its inner assignments explicit (w) and its tear variable an
// algebraic slot; the explicit d in w; the when-equation's n a discrete variable; one residual row
// per remaining equation in BLT order.
model LayoutMix
  Real x(start = 1, fixed = true);
  Real a;
  Real b;
  Real c;
  Real d;
  Integer n(start = 0);
equation
  der(x) = -a;
  a = b + sin(time);
  b = 2 * c - 1;
  c = a * a / 4 + 0.1;
  d = 2 * x;
  when x < 0.5 then
    n = pre(n) + 1;
  end when;
end LayoutMix;

// Result:
// solver vector: 2 (1 differential)
//   y[0] = x, yp[0] = der(x)
//   y[1] = b
// explicit unknowns (w, in BLT order): 3
//   w[0] = a from a = b + sin(time)
//   w[1] = c from b = 2 * c - 1
//   w[2] = d from d = 2 * x
// discrete variables (ModelData::discretes): 1
//   discretes[0] = n (when-clause 0)
// residual rows: 2
//   r[0]: c = a * a / 4 + 0.1
//   r[1]: der(x) = -a
// exit: 0
// endResult
