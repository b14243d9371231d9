// Undamped oscillators coupled through a dense stiffness matrix, M der(v) = -K q (M = I), the form
// of a reduced super-element: K*q stays one loop over rows in the generated code and the 120
// unknowns go to KLU with the analytic Jacobian.
model DenseMatrix
  parameter Integer n = 60;
  parameter Real K[n, n] = {{if i == j then 2.0 + i / n else -1.0 / n for j in 1:n} for i in 1:n};
  Real q[n](start = {0.01 * i / n for i in 1:n}, each fixed = true);
  Real v[n](each start = 0, each fixed = true);
equation
  der(q) = v;
  der(v) = -K * q;
  annotation(experiment(StopTime = 2, Interval = 0.05, Tolerance = 1e-10));
end DenseMatrix;
