// vmtc: flatten -m VMT.CNC.SCurveSetpoint
// The setpoint generator as a top-level block: its outputs s, v, a stay outputs. Checked by hand
// against the derivation in docs/library.md (segment times, the reduced peak velocity, the mirrored
// second half).

// Result:
// class VMT.CNC.SCurveSetpoint "Jerk-limited (7-segment S-curve) rest-to-rest setpoint: position, velocity, acceleration"
//   parameter Real s_start(final quantity = "Length", final unit = "m") = 0 "position at the start of the move";
//   parameter Real L(final quantity = "Length", final unit = "m") = 0.1 "signed length of the move (s_end = s_start + L), not zero";
//   parameter Real V(final quantity = "Velocity", final unit = "m/s", min = 0) = 0.5 "velocity limit";
//   parameter Real A(final quantity = "Acceleration", final unit = "m/s2", min = 0) = 5 "acceleration limit";
//   parameter Real J(final quantity = "Jerk", final unit = "m/s3", min = 0) = 50 "jerk limit";
//   parameter Real startTime(final quantity = "Time", final unit = "s") = 0 "time at which the move starts";
//   final parameter Real D(final quantity = "Length", final unit = "m", min = 0) = abs(L) "distance travelled";
//   final parameter Real direction = if L >= 0 then 1 else -1 "direction of the move";
//   final parameter Real D_V(final quantity = "Length", final unit = "m", min = 0) = if V * J >= A ^ 2 then V * (V / A + A / J) else 2 * V * sqrt(V / J) "distance needed to reach V from rest and to stop again";
//   final parameter Real Vr(final quantity = "Velocity", final unit = "m/s") = if D >= D_V then V elseif D >= 2 * A ^ 3 / J ^ 2 then (sqrt((A ^ 2 / J) ^ 2 + 4 * A * D) - A ^ 2 / J) / 2 else (D ^ 2 * J / 4) ^ (1 / 3) "peak velocity: V, or lower when the move is too short for a cruise phase";
//   final parameter Real Ar(final quantity = "Acceleration", final unit = "m/s2") = if Vr * J >= A ^ 2 then A else sqrt(Vr * J) "peak acceleration: A, or lower when Vr*J < A^2";
//   final parameter Real Tj(final quantity = "Time", final unit = "s") = Ar / J "duration of each of the four jerk phases";
//   final parameter Real Ta(final quantity = "Time", final unit = "s") = max(Vr / Ar - Tj, 0) "duration of each constant-acceleration phase";
//   final parameter Real Tacc(final quantity = "Time", final unit = "s") = 2 * Tj + Ta "duration of the acceleration (and of the deceleration) phase";
//   final parameter Real Tv(final quantity = "Time", final unit = "s") = max(D / Vr - Tacc, 0) "duration of the cruise phase";
//   final parameter Real T(final quantity = "Time", final unit = "s") = 2 * Tacc + Tv "duration of the whole move";
//   output Real s(unit = "m") "position setpoint";
//   output Real v(unit = "m/s") "velocity setpoint";
//   output Real a(unit = "m/s2") "acceleration setpoint";
// protected
//   final parameter Real v1(final quantity = "Velocity", final unit = "m/s") = J * Tj ^ 2 / 2 "speed at the end of the first jerk phase";
//   final parameter Real s1(final quantity = "Length", final unit = "m", min = 0) = J * Tj ^ 3 / 6 "distance at the end of the first jerk phase";
//   final parameter Real v2(final quantity = "Velocity", final unit = "m/s") = v1 + Ar * Ta "speed at the end of the constant-acceleration phase";
//   final parameter Real s2(final quantity = "Length", final unit = "m", min = 0) = s1 + v1 * Ta + Ar * Ta ^ 2 / 2 "distance at the end of the constant-acceleration phase";
//   final parameter Real s3(final quantity = "Length", final unit = "m", min = 0) = Vr * Tacc / 2 "distance at the end of the acceleration phase";
//   Real tau(final quantity = "Time", final unit = "s") "time to the nearer end of the move (0 before and after it)";
//   Real tau3(final quantity = "Time", final unit = "s") "time since the start of the third (or fifth) segment";
//   Real aHalf(final quantity = "Acceleration", final unit = "m/s2") "acceleration of the acceleration half of the profile at tau";
//   Real vHalf(final quantity = "Velocity", final unit = "m/s") "velocity of the acceleration half at tau";
//   Real sHalf(final quantity = "Length", final unit = "m", min = 0) "distance of the acceleration half at tau";
// equation
//   assert(D > 0 and V > 0 and A > 0 and J > 0, "SCurveSetpoint: L must not be zero and V, A, J must be positive");
//   tau = max(0, min(time - startTime, T - (time - startTime)));
//   tau3 = tau - Tj - Ta;
//   aHalf = if tau < Tj then J * tau elseif tau < Tj + Ta then Ar elseif tau < Tacc then Ar - J * tau3 else 0;
//   vHalf = if tau < Tj then J * tau ^ 2 / 2 elseif tau < Tj + Ta then v1 + Ar * (tau - Tj) elseif tau < Tacc then v2 + Ar * tau3 - J * tau3 ^ 2 / 2 else Vr;
//   sHalf = if tau < Tj then J * tau ^ 3 / 6 elseif tau < Tj + Ta then s1 + v1 * (tau - Tj) + Ar * (tau - Tj) ^ 2 / 2 elseif tau < Tacc then s2 + v2 * tau3 + Ar * tau3 ^ 2 / 2 - J * tau3 ^ 3 / 6 else s3 + Vr * (tau - Tacc);
//   s = s_start + direction * (if time - startTime <= T / 2 then sHalf else D - sHalf);
//   v = direction * vHalf;
//   a = direction * (if time - startTime <= T / 2 then aHalf else -aHalf);
// end VMT.CNC.SCurveSetpoint;
// exit: 0
// endResult
