// An initialization system without a solution: 1e-6 (x * x + 1) = 0 has no real root, while the
// other initial equations (der(y) = 0, so y = 1, and der(p) = 0, so p = 1e7, in a row of
// 1e12 Pa/s terms) are easily met. The run falls back to the start values of the states with a
// warning that names the impossible initial equation first, by its scaled residual: about 1 in
// units of its own row, although its absolute residual is only 1e-6.
model InitialFailure
  Real x(start = 0.5);
  Real y(start = 0);
  Real p(start = 9e6) "pressure [Pa]";
equation
  der(x) = -x;
  der(y) = 1 - y;
  der(p) = 1e12 * (1 - p / 1e7);
initial equation
  1e-6 * (x * x + 1) = 0;
  der(y) = 0;
  der(p) = 0;
end InitialFailure;
