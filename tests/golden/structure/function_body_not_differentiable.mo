// vmtc: check -m BodyNotDifferentiable
// The body of 'position' calls an external function without a derivative: vmtc cannot
// differentiate it either, and the error names both.
model BodyNotDifferentiable
  function wave
    input Real t;
    output Real w;
  external "C" w = sin(t);
  end wave;
  function position
    input Real t;
    output Real s;
  algorithm
    s := 2 * wave(t);
  end position;
  Real s, v;
equation
  s = position(time);
  der(s) = v;
end BodyNotDifferentiable;

// Result:
// model BodyNotDifferentiable
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        2 (0 initial)
//   balanced:         yes
// structure/function_body_not_differentiable.mo:18:3: error[S002]: index reduction must differentiate this equation, but no derivative is known for function 'BodyNotDifferentiable.position', and its body cannot be differentiated: no derivative is known for function 'BodyNotDifferentiable.wave', and its body cannot be differentiated: it is an external function
//  18 |   s = position(time);
//     |   ^~~~~~~~~~~~~~~~~~
// help: give function 'BodyNotDifferentiable.position' a derivative annotation (annotation(derivative = fder), MLS 12.7.1)
// 1 error found
// exit: 1
// endResult
