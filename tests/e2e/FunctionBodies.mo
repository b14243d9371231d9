// Functions without derivative annotations, differentiated from their algorithms by vmtc
// (compiler/differentiate): a prescribed position computed with a for-loop and an if, which index
// reduction differentiates twice for the force, and a state equation through a while-loop, whose
// analytic Jacobian needs the derivative of that function.
model FunctionBodies
  function position "(1 + a t)^3 + sin(2 t)/4, the cube by repeated multiplication"
    input Real t;
    input Real a;
    output Real s;
  protected
    Real u;
  algorithm
    u := 1;
    for k in 1:3 loop
      u := u * (1 + a * t);
    end for;
    if t >= 0 then
      s := u + sin(2 * t) / 4;
    else
      s := u;
    end if;
  end position;

  function cube "x^3 by a while-loop"
    input Real x;
    output Real r;
  protected
    Integer i;
  algorithm
    r := 1;
    i := 0;
    while i < 3 loop
      r := r * x;
      i := i + 1;
    end while;
  end cube;

  parameter Real m = 2, a = 0.5;
  Real s, v, f;
  Real z(start = 1, fixed = true);
equation
  s = position(time, a);
  der(s) = v;
  m * der(v) = f;
  der(z) = -cube(z);
  annotation(experiment(StopTime = 2, Interval = 0.05, Tolerance = 1e-9));
end FunctionBodies;
