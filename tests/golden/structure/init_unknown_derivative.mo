// vmtc: check -m InitUnknownDerivative
// An initial equation on the derivative of an algebraic variable the equations never
// differentiate (S031).
model InitUnknownDerivative
  Real x(start = 1, fixed = true);
  Real y;
equation
  der(x) = -x;
  y = 2 * x;
initial equation
  der(y) = 0;
end InitUnknownDerivative;

// Result:
// model InitUnknownDerivative
//   variables:        2 scalars (2 unknowns, 0 top-level inputs, 0 parameters, 0 constants)
//   state candidates: 1
//   equations:        2 (1 initial)
//   balanced:         yes
// structure/init_unknown_derivative.mo:11:3: error[S031]: the initial condition der(y) = 0 uses der(y), which the equations do not contain
//  11 |   der(y) = 0;
//     |   ^~~~~~~~~~
// help: initial conditions can use the variables of the model and the derivatives its equations contain
// 1 error found
// exit: 1
// endResult
