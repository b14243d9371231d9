// Modelica functions in a simulated model: a for-loop with a protected accumulator and a default
// input, a while-loop with if/else and Integer arithmetic, and two external "C" functions from the
// C library (one linked through its Library annotation, one with Integer arguments). halve(z)
// depends on a state: vmtc differentiates its body for the Jacobian; cExp(-q) depends on a state
// too and, external, has no derivative: the model falls back to the difference Jacobian.
model UserFunctions
  function taylorExp "exp(x) by its Taylor series to n terms"
    input Real x;
    input Integer n = 20;
    output Real y;
  protected
    Real term = 1;
  algorithm
    y := 1;
    for i in 1:n loop
      term := term * x / i;
      y := y + term;
    end for;
  end taylorExp;

  function stepsToOne "steps of the Collatz iteration from n down to 1"
    input Integer n;
    output Integer steps;
  protected
    Integer m = n;
  algorithm
    steps := 0;
    while m > 1 loop
      if mod(m, 2) == 0 then
        m := div(m, 2);
      else
        m := 3 * m + 1;
      end if;
      steps := steps + 1;
    end while;
  end stepsToOne;

  function cExp "exp of the C library"
    input Real u;
    output Real y;
  external "C" y = exp(u) annotation(Library = "m");
  end cExp;

  function cAbs "abs of the C library (int)"
    input Integer i;
    output Integer j;
  external "C" j = abs(i);
  end cAbs;

  function realRangeLength "iterations of a for-loop over 0:0.1:0.3 (4; rounding must not drop one)"
    output Integer count;
  algorithm
    count := 0;
    for v in 0:0.1:0.3 loop
      count := count + 1;
    end for;
  end realRangeLength;

  function halve
    input Real u;
    output Real v;
  algorithm
    v := u / 2;
  end halve;

  Real x(start = 0, fixed = true) "x = 1 - exp(-t)";
  Real z(start = 1, fixed = true) "z = exp(-t/2)";
  Real q(start = 0, fixed = true) "q = log(1 + t)";
  Real y "taylorExp(-time)";
  Integer collatz "stepsToOne(27)";
  Integer rangeLength "realRangeLength()";
equation
  der(x) = cExp(-time) * cAbs(-2) / 2;
  der(z) = -halve(z);
  der(q) = cExp(-q);
  y = taylorExp(-time);
  collatz = stepsToOne(27);
  rangeLength = realRangeLength();
  annotation(experiment(StopTime = 2, Interval = 0.1, Tolerance = 1e-9));
end UserFunctions;
