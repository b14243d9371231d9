// An initial algorithm (MLS 8.6, 11.1.2) gives the states their initial values: x starts the
// section from its start value 1 (it is read before it is assigned), so x(0) = 2, and
// v(0) = 3 x(0) + k with the discrete k at its start value 1: v(0) = 7.
model AlgorithmInitial
  Real x(start = 1);
  Real v;
  discrete Real k(start = 1);
initial algorithm
  x := x + 1;
  v := 3 * x + k;
equation
  der(x) = v;
  der(v) = -x;
  when time > 10 then
    k = 0;
  end when;
  annotation(experiment(StopTime = 3, Interval = 0.1));
end AlgorithmInitial;
