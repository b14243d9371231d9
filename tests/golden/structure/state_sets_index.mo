// vmtc: --dump=index -m Pendulum
// The Cartesian pendulum: the constraint's Jacobian (2x, 2y) depends on the position, so no fixed
// choice of states is valid over a swing. Expected (Mattsson and Soederlind 1993, dynamic dummy
// derivatives; OpenModelica's state sets): two sets, 1 state of {x, y} at position level and 1 of
// {vx, vy, der(x), der(y)} at velocity level, each with s = A * x and der(s) = A * der(x); every
// candidate's derivative is a dummy, and no equation of a set is solved explicitly for a
// candidate (its coefficient 2x or 2y vanishes somewhere on the swing).
model Pendulum
  parameter Real L = 1, m = 1, g = 9.81;
  Real x(start = 1), y(start = 0), vx, vy, F;
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -x * F / L;
  m * der(vy) = -y * F / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
end Pendulum;

// Result:
// index reduction of Pendulum: 4 equations differentiated
//   d/dt line 16: 0 = der(y) * (y * 2.0) + der(x) * (x * 2.0)
//   d/dt d/dt line 16: 0 = der(x) * (der(x) * 2.0) + (x * 2.0) * der(der(x)) + der(y) * (der(y) * 2.0) + (y * 2.0) * der(der(y))
//   d/dt line 12: 0 = der(der(x)) - der(vx)
//   d/dt line 13: 0 = der(der(y)) - der(vy)
//   state $stateSet1.x[1]
//   state $stateSet2.x[1]
//   dummy derivative der(x)
//   dummy derivative der(y)
//   dummy derivative der(vx)
//   dummy derivative der(vy)
//   dummy derivative der(der(x))
//   dummy derivative der(der(y))
//   dynamic state set 1: 1 of {vx, vy, der(x), der(y)}, pivoting the Jacobian of d/dt d/dt line 16, d/dt line 12, d/dt line 13
//     $stateSet1.x[1] = $stateSet1.A[1,:] * {vx, vy, der(x), der(y)}
//     der($stateSet1.x[1]) = $stateSet1.A[1,:] * der({vx, vy, der(x), der(y)})
//   dynamic state set 2: 1 of {x, y}, pivoting the Jacobian of d/dt line 16
//     $stateSet2.x[1] = $stateSet2.A[1,:] * {x, y}
//     der($stateSet2.x[1]) = $stateSet2.A[1,:] * der({x, y})
// exit: 0
// endResult
