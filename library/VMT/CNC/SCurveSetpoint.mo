within VMT.CNC;
block SCurveSetpoint "Jerk-limited (7-segment S-curve) rest-to-rest setpoint: position, velocity, acceleration"
  parameter Units.Position s_start = 0 "position at the start of the move";
  parameter Units.Length L = 0.1 "signed length of the move (s_end = s_start + L), not zero";
  parameter Units.Velocity V(min = 0) = 0.5 "velocity limit";
  parameter Units.Acceleration A(min = 0) = 5 "acceleration limit";
  parameter Units.Jerk J(min = 0) = 50 "jerk limit";
  parameter Units.Time startTime = 0 "time at which the move starts";
  final parameter Units.Distance D = abs(L) "distance travelled";
  final parameter Real direction = if L >= 0 then 1 else -1 "direction of the move";
  final parameter Units.Distance D_V = if V*J >= A^2 then V*(V/A + A/J) else 2*V*sqrt(V/J)
    "distance needed to reach V from rest and to stop again";
  final parameter Units.Velocity Vr = if D >= D_V then V
    elseif D >= 2*A^3/J^2 then (sqrt((A^2/J)^2 + 4*A*D) - A^2/J)/2
    else (D^2*J/4)^(1/3) "peak velocity: V, or lower when the move is too short for a cruise phase";
  final parameter Units.Acceleration Ar = if Vr*J >= A^2 then A else sqrt(Vr*J)
    "peak acceleration: A, or lower when Vr*J < A^2";
  final parameter Units.Time Tj = Ar/J "duration of each of the four jerk phases";
  final parameter Units.Time Ta = max(Vr/Ar - Tj, 0) "duration of each constant-acceleration phase";
  final parameter Units.Time Tacc = 2*Tj + Ta "duration of the acceleration (and of the deceleration) phase";
  final parameter Units.Time Tv = max(D/Vr - Tacc, 0) "duration of the cruise phase";
  final parameter Units.Time T = 2*Tacc + Tv "duration of the whole move";
  Control.RealOutput s(unit = "m") "position setpoint";
  Control.RealOutput v(unit = "m/s") "velocity setpoint";
  Control.RealOutput a(unit = "m/s2") "acceleration setpoint";
protected
  final parameter Units.Velocity v1 = J*Tj^2/2 "speed at the end of the first jerk phase";
  final parameter Units.Distance s1 = J*Tj^3/6 "distance at the end of the first jerk phase";
  final parameter Units.Velocity v2 = v1 + Ar*Ta "speed at the end of the constant-acceleration phase";
  final parameter Units.Distance s2 = s1 + v1*Ta + Ar*Ta^2/2 "distance at the end of the constant-acceleration phase";
  final parameter Units.Distance s3 = Vr*Tacc/2 "distance at the end of the acceleration phase";
  Units.Time tau "time to the nearer end of the move (0 before and after it)";
  Units.Time tau3 "time since the start of the third (or fifth) segment";
  Units.Acceleration aHalf "acceleration of the acceleration half of the profile at tau";
  Units.Velocity vHalf "velocity of the acceleration half at tau";
  Units.Distance sHalf "distance of the acceleration half at tau";
equation
  assert(D > 0 and V > 0 and A > 0 and J > 0, "SCurveSetpoint: L must not be zero and V, A, J must be positive");
  tau = max(0, min(time - startTime, T - (time - startTime)));
  tau3 = tau - Tj - Ta;
  aHalf = if tau < Tj then J*tau
    elseif tau < Tj + Ta then Ar
    elseif tau < Tacc then Ar - J*tau3
    else 0;
  vHalf = if tau < Tj then J*tau^2/2
    elseif tau < Tj + Ta then v1 + Ar*(tau - Tj)
    elseif tau < Tacc then v2 + Ar*tau3 - J*tau3^2/2
    else Vr;
  sHalf = if tau < Tj then J*tau^3/6
    elseif tau < Tj + Ta then s1 + v1*(tau - Tj) + Ar*(tau - Tj)^2/2
    elseif tau < Tacc then s2 + v2*tau3 + Ar*tau3^2/2 - J*tau3^3/6
    else s3 + Vr*(tau - Tacc);
  s = s_start + direction*(if time - startTime <= T/2 then sHalf else D - sHalf);
  v = direction*vHalf;
  a = direction*(if time - startTime <= T/2 then aHalf else -aHalf);
  annotation(Documentation(info = "<html>
<p>Seven segments: jerk +J, acceleration Ar, jerk -J, cruise at Vr, jerk -J, deceleration -Ar, jerk +J.
When both limits are reached, <code>Tj = A/J</code>, <code>Ta = V/A - A/J</code> and the move lasts
<code>T = L/V + V/A + A/J</code>. If <code>V*J &lt; A^2</code> the acceleration limit is never reached:
<code>Ar = sqrt(V*J)</code>, <code>Tj = sqrt(V/J)</code>, <code>Ta = 0</code>. If the cruise time would be
negative (a short move), V is lowered to the largest <code>Vr</code> whose acceleration and deceleration
cover exactly <code>L</code>: <code>Vr^2 + Vr*A^2/J - A*L = 0</code> while <code>L &ge; 2*A^3/J^2</code>,
else <code>Vr = (L^2*J/4)^(1/3)</code>.</p>
<p>The segment times are parameters. The profile is point-symmetric about <code>T/2</code>, so the
outputs are written with if-expressions over the acceleration half only, evaluated at
<code>tau</code>, the time to the nearer end of the move: <code>s(t) = L - s(T - t)</code>,
<code>v(t) = v(T - t)</code>, <code>a(t) = -a(T - t)</code> in the second half. Before
<code>startTime</code> the output rests at <code>s_start</code>, after the move at <code>s_start + L</code>.
The acceleration is continuous; the jerk is piecewise constant.</p>
</html>"));
end SCurveSetpoint;
