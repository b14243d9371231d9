// vmtc: --dump=blt -m Pendulum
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
// blt of Pendulum: 5 blocks
//   1: implicit, 2 equations for y x
//      0 = x ^ 2.0 + y ^ 2.0 - (L ^ 2.0)  // line 16
//      0 = $stateSet2.x[1] - (x * $stateSet2.A[1,1] + y * $stateSet2.A[1,2])  // line 16
//   2: implicit, 4 equations for vx der(y) der(x) vy
//      0 = der(x) - vx  // line 12
//      0 = der(y) - vy  // line 13
//      0 = der(y) * (y * 2.0) + der(x) * (x * 2.0)  // d/dt line 16
//      0 = $stateSet1.x[1] - (vx * $stateSet1.A[1,1] + vy * $stateSet1.A[1,2] + der(x) * $stateSet1.A[1,3] + der(y) * $stateSet1.A[1,4])  // line 16
//   3: implicit, 5 equations for F der(vy) der(der(x)) der(vx) der(der(y))
//      0 = (x * F) / L + m * der(vx)  // line 14
//      0 = m * der(vy) - (-((y * F) / L) - (m * g))  // line 15
//      0 = der(x) * (der(x) * 2.0) + (x * 2.0) * der(der(x)) + der(y) * (der(y) * 2.0) + (y * 2.0) * der(der(y))  // d/dt d/dt line 16
//      0 = der(der(x)) - der(vx)  // d/dt line 12
//      0 = der(der(y)) - der(vy)  // d/dt line 13
//      torn: iterating on F der(der(x)) der(der(y))
//        der(vx) := -(((x * F) / L) / m)  // line 14
//        der(vy) := -(((y * F) / L + m * g) / m)  // line 15
//   4: implicit, 1 equation for der($stateSet1.x[1])
//      0 = der($stateSet1.x[1]) - (der(vx) * $stateSet1.A[1,1] + der(vy) * $stateSet1.A[1,2] + der(der(x)) * $stateSet1.A[1,3] + der(der(y)) * $stateSet1.A[1,4])  // line 16
//   5: implicit, 1 equation for der($stateSet2.x[1])
//      0 = der($stateSet2.x[1]) - (der(x) * $stateSet2.A[1,1] + der(y) * $stateSet2.A[1,2])  // line 16
// exit: 0
// endResult
