#!/usr/bin/env python3
"""Component tests of library/VMT: small models (tests/e2e/library/*.mo) simulated with vmtc and
compared with references computed here, independently of the simulation (closed forms or exact
recursions, each naming its source). Usage:
    run_library.py VMTC CASE [-p name=value ...]
CASE: oscillators, transmissions, continuous_blocks, discrete_pi, scurve, prescribed_motion, motor_limit, cascade,
fast_axis_move, spring_mass_example, gear_train_example, pi_speed_loop_example, notch, frame_oscillator.
Extra -p options go to `vmtc simulate` and change the simulated model but not the reference: a
wrong parameter must make the case fail (e.g. `run_library.py vmtc oscillators -p m=2.02`).

Tolerances: every model runs at a relative tolerance of 1e-8..1e-9 (its experiment annotation), so
continuous results carry errors of order 1e-8 of their scale; the checks allow 1e-6 of the scale
unless a case says otherwise. Algebraic outputs of exact inputs (the S-curve) are compared to 1e-9.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from run_e2e import check  # noqa: E402  (the comparison of the e2e tests)

EXTRA = []  # -p options from the command line


def simulate(vmtc, tmp, model, *options):
    """Simulates tests/e2e/library/MODEL.mo; rows as dictionaries name -> value."""
    return run_model(vmtc, tmp, model, list(options), [os.path.join(HERE, "library", model + ".mo")])


def run_model(vmtc, tmp, model, options, files=()):
    result = os.path.join(tmp, model.replace(".", "_") + ".csv")
    command = [vmtc, "simulate", *files, "-m", model, "-r", result, "--quiet", *options, *EXTRA]
    run = subprocess.run(command, capture_output=True, text=True, timeout=900)
    if run.returncode != 0:
        sys.exit(f"simulation failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")
    with open(result) as f:
        rows = list(csv.reader(f))
    return [dict(zip(rows[0], map(float, r))) for r in rows[1:]]


def crossings(times, values):
    """Times of the zero crossings of a sampled signal (linear interpolation between samples)."""
    found = []
    for (t0, x0), (t1, x1) in zip(zip(times, values), zip(times[1:], values[1:])):
        if x0 == 0 or x0 * x1 < 0:
            found.append(t0 + (t1 - t0) * x0 / (x0 - x1))
    return found


def mean_half_period(times, values):
    zeros = crossings(times, values)
    if len(zeros) < 4:
        sys.exit(f"only {len(zeros)} zero crossings: the oscillator does not oscillate")
    return (zeros[-1] - zeros[0]) / (len(zeros) - 1)


def oscillators(vmtc, tmp):
    # References: free vibration of a single-degree-of-freedom system (S. S. Rao, Mechanical
    # Vibrations, 6th ed. 2017, sect. 2.2 and 2.6): undamped x = x0 cos(w t), w = sqrt(c/m), period
    # 2 pi sqrt(m/c); viscously damped (zeta = d/(2 sqrt(c m)) < 1) x = x0 exp(-zeta w t)
    # (cos(wd t) + zeta/sqrt(1 - zeta^2) sin(wd t)), wd = w sqrt(1 - zeta^2), logarithmic decrement
    # 2 pi zeta/sqrt(1 - zeta^2) between successive peaks; torsional: period 2 pi sqrt(J/k).
    m, c, d, x0, J, k, phi0 = 2.0, 5e3, 20.0, 0.01, 0.5, 800.0, 0.1
    w = math.sqrt(c / m)
    zeta = d / (2 * math.sqrt(c * m))
    wd = w * math.sqrt(1 - zeta ** 2)
    wt = math.sqrt(k / J)
    rows = simulate(vmtc, tmp, "Oscillators")
    t = [r["time"] for r in rows]
    for r in rows:
        s = r["time"]
        # 1e-5 of the amplitude: the phase error of the integration grows with the number of periods
        # (8 in 1 s) and reaches about 1e-6 of the amplitude at rtol 1e-9.
        check(f"x1({s})", r["x1"], x0 * math.cos(w * s), 1e-5 * x0)
        check(f"x2({s})", r["x2"], x0 * math.exp(-zeta * w * s) * (math.cos(wd * s) + zeta / math.sqrt(1 - zeta ** 2) * math.sin(wd * s)), 1e-5 * x0)
        # spring-damper force c x + d x' with x' = -x0 w/sqrt(1 - zeta^2) exp(-zeta w t) sin(wd t)
        x2 = x0 * math.exp(-zeta * w * s) * (math.cos(wd * s) + zeta / math.sqrt(1 - zeta ** 2) * math.sin(wd * s))
        v2 = -x0 * w / math.sqrt(1 - zeta ** 2) * math.exp(-zeta * w * s) * math.sin(wd * s)
        check(f"f2({s})", r["f2"], c * x2 + d * v2, 1e-5 * c * x0)
        check(f"phi({s})", r["phi"], phi0 * math.cos(wt * s), 1e-5 * phi0)
        # Ideal sensors and linear scales exert no force (the oscillators above would change) and
        # read x1 = x0 cos(w t), x1' = -x0 w sin(w t), x1'' = -x0 w^2 cos(w t); scale1 reads
        # x1 - 0 + offset (offset 0.25 m), scale12 reads x1 - x2; the disc's angle and speed sensors
        # read phi0 cos(wt t) and -phi0 wt sin(wt t).
        check(f"s1({s})", r["s1"], x0 * math.cos(w * s), 1e-5 * x0)
        check(f"v1({s})", r["v1"], -x0 * w * math.sin(w * s), 1e-5 * x0 * w)
        check(f"a1({s})", r["a1"], -x0 * w ** 2 * math.cos(w * s), 1e-5 * x0 * w ** 2)
        check(f"r1({s})", r["r1"], x0 * math.cos(w * s) + 0.25, 1e-5 * x0)
        check(f"r12({s})", r["r12"], x0 * math.cos(w * s) - x2, 2e-5 * x0)
        check(f"phi_s({s})", r["phi_s"], phi0 * math.cos(wt * s), 1e-5 * phi0)
        check(f"w_s({s})", r["w_s"], -phi0 * wt * math.sin(wt * s), 1e-5 * phi0 * wt)
    # Periods from the zero crossings: linear interpolation over a 1e-4 s output step errs by far
    # less than 1e-6 of a period; checked to 1e-5 relative.
    check("undamped period", 2 * mean_half_period(t, [r["x1"] for r in rows]), 2 * math.pi * math.sqrt(m / c), 1e-5 * 2 * math.pi / w)
    check("damped period", 2 * mean_half_period(t, [r["x2"] for r in rows]), 2 * math.pi / wd, 1e-5 * 2 * math.pi / wd)
    check("torsional period", 2 * mean_half_period(t, [r["phi"] for r in rows]), 2 * math.pi * math.sqrt(J / k), 1e-5 * 2 * math.pi / wt)
    # Logarithmic decrement from the first two positive peaks (sampled: the peak value of a sample
    # differs from the true peak by about x0 (wd dt)^2/8 = 3e-8 x0; checked to 1e-4).
    x2 = [r["x2"] for r in rows]
    peaks = [x2[i] for i in range(1, len(x2) - 1) if x2[i] > x2[i - 1] and x2[i] >= x2[i + 1] and x2[i] > 0]
    check("logarithmic decrement", math.log(peaks[0] / peaks[1]), 2 * math.pi * zeta / math.sqrt(1 - zeta ** 2), 1e-4)
    return len(rows)


def transmissions(vmtc, tmp):
    T, J1, J2, ratio, b = 2.0, 0.01, 0.5, 4.0, 0.3
    Tp, Jp, r, mr = 1.0, 2e-3, 0.04, 20.0
    Ts, lead, ct, ca = 5.0, 0.02, 1e4, 2e8
    rows = simulate(vmtc, tmp, "Transmissions")
    # Gear (reference: the equation of motion reduced to the output shaft, e.g. Rao sect. 1.9 /
    # any dynamics text: (J2 + ratio^2 J1) w2' = ratio T - b w2, so from rest
    # w2 = (ratio T/b)(1 - exp(-t/tau)), tau = (J2 + ratio^2 J1)/b; the ideal gear gives phi1 = ratio phi2,
    # w1 = ratio w2; torques from Newton on each inertia: tau_a = T - J1 w1', tau_b = -(J2 w2' + b w2).
    Jeq = J2 + ratio ** 2 * J1
    tau = Jeq / b
    wmax = ratio * T / b
    for row in rows:
        t = row["time"]
        w2 = wmax * (1 - math.exp(-t / tau))
        phi2 = wmax * (t - tau * (1 - math.exp(-t / tau)))
        dw2 = wmax / tau * math.exp(-t / tau)
        check(f"w2({t})", row["w2"], w2, 1e-6 * wmax)
        check(f"phi2({t})", row["phi2"], phi2, 1e-6 * wmax)
        check(f"w1({t})", row["w1"], ratio * w2, 1e-6 * ratio * wmax)
        check(f"phi1({t})", row["phi1"], ratio * phi2, 1e-6 * ratio * wmax)
        check(f"tau_a({t})", row["tau_a"], T - J1 * ratio * dw2, 1e-6 * T)
        check(f"tau_b({t})", row["tau_b"], -(J2 * dw2 + b * w2), 1e-6 * ratio * T)
        # Rack and pinion (reference: one degree of freedom phi with the rack mass referred to the
        # pinion, J = Jp + m r^2: phi = Tp/J t^2/2, s = r phi; the rack's cut force is -m s'').
        alpha = Tp / (Jp + mr * r ** 2)
        check(f"phi_pinion({t})", row["phi_pinion"], alpha * t * t / 2, 1e-6 * alpha)
        check(f"s_rack({t})", row["s_rack"], r * alpha * t * t / 2, 1e-6 * r * alpha)
        check(f"f_rack({t})", row["f_rack"], -mr * r * alpha, 1e-6 * mr * r * alpha)
    # Ball screw with a blocked nut. Reference 1, dynamics: an independent formulation solved with
    # scipy: screw inertia J (angle phi, speed w) and the massless node between the torsion spring and
    # the screw (angle th, the screw side of the axial spring at th/i, i = 2 pi/lead rad/m); the axial
    # spring-damper referred to the shaft is ca/i^2, da/i^2 (power balance of the ideal screw), so
    # J w' = Ts - tq, tq = ct (phi - th) + dt (w - th') = (ca th + da th')/i^2, and the nut flange's
    # cut force is -(ca th + da th')/i. Solved at rtol 1e-11, compared to 1e-5 of the static values
    # (the model runs at rtol 1e-8, and its phase error grows over the ~100 periods of the 207 Hz mode).
    # Reference 2, statics (two springs in series through the screw): the stop takes the axial force
    # i Ts, the nut flange's cut force is -i Ts, the shaft turns Ts/ct + i^2 Ts/ca. The slowest mode
    # decays at 112 1/s (eigenvalues of the linear reference), so it has died out after 0.5 s.
    from scipy.integrate import solve_ivp
    dt, da = 3.0, 2e4
    i = 2 * math.pi / lead
    def screw(t, y):
        phi, w, th = y
        dth = (ct * (phi - th) + dt * w - ca / i ** 2 * th) / (dt + da / i ** 2)
        tq = ct * (phi - th) + dt * (w - dth)
        return [w, (Ts - tq) / J_screw, dth]
    J_screw = 1e-3
    times = [row["time"] for row in rows]
    ref = solve_ivp(screw, (0, times[-1]), [0, 0, 0], t_eval=times, method="Radau", rtol=1e-11, atol=1e-14)
    phi_static = Ts * (1 / ct + i ** 2 / ca)
    for row, phi, w, th in zip(rows, ref.y[0], ref.y[1], ref.y[2]):
        dth = (ct * (phi - th) + dt * w - ca / i ** 2 * th) / (dt + da / i ** 2)
        check(f"phi_screw({row['time']})", row["phi_screw"], phi, 1e-5 * phi_static)
        check(f"f_nut({row['time']})", row["f_nut"], -(ca * th + da * dth) / i, 1e-5 * i * Ts)
    # Ball screw moving the table mass mt (same massless-node formulation; the axial force on the
    # table is F = ca (th/i - s) + da (th'/i - v) and the node balance tq = F/i gives th'). Its
    # kinematics: the nut travels lead/(2 pi) per radian, s = phi/i up to the elastic deflections,
    # which the dynamic reference contains. Compared to 1e-5 of the travel at the end.
    mt = 50.0
    def moving(t, y):
        phi, w, th, s, v = y
        dth = (ct * (phi - th) + dt * w - ca * (th / i - s) / i + da * v / i) / (dt + da / i ** 2)
        tq = ct * (phi - th) + dt * (w - dth)
        return [w, (Ts - tq) / J_screw, dth, v, i * tq / mt]
    ref2 = solve_ivp(moving, (0, times[-1]), [0, 0, 0, 0, 0], t_eval=times, method="Radau", rtol=1e-11, atol=1e-14)
    travel = ref2.y[3][-1]
    for row, phi, s in zip(rows, ref2.y[0], ref2.y[3]):
        check(f"phi_screw2({row['time']})", row["phi_screw2"], phi, 1e-5 * travel * i)
        check(f"s_table({row['time']})", row["s_table"], s, 1e-5 * travel)
    # rigid limit as a plausibility bound: J_eff = J + mt/i^2, s = Ts/(i J_eff) t^2/2, within 1 %
    t_end = times[-1]
    check("ball screw travel vs rigid kinematics", rows[-1]["s_table"], Ts / (i * (J_screw + mt / i ** 2)) * t_end ** 2 / 2, 0.01 * travel)
    check("nut travel per screw angle", rows[-1]["s_table"] / rows[-1]["phi_screw2"], lead / (2 * math.pi), 1e-3 * lead / (2 * math.pi))
    last = rows[-1]
    check("ball screw static angle", last["phi_screw"], phi_static, 1e-6 * phi_static)
    check("ball screw nut force", last["f_nut"], -i * Ts, 1e-6 * i * Ts)
    return len(rows)


def continuous_blocks(vmtc, tmp):
    h, k1, T1, k2, f0, D, ki, yi0, rate, uMax, uMin = 2.0, 1.5, 0.2, 0.8, 2.0, 0.3, 3.0, -1.0, 4.0, 1.5, -0.5
    kc, Ti, u_ff, yMax = 2.0, 0.5, 0.3, 1.0
    w0 = 2 * math.pi * f0
    wd = w0 * math.sqrt(1 - D ** 2)
    rows = simulate(vmtc, tmp, "ContinuousBlocks")
    for row in rows:
        t = row["time"]
        # PT1: y = k h (1 - exp(-t/T)) (step response of k/(T s + 1); K. Ogata, Modern Control
        # Engineering, 5th ed. 2010, sect. 5-2).
        check(f"PT1({t})", row["y1"], k1 * h * (1 - math.exp(-t / T1)), 1e-6 * k1 * h)
        # PT2, underdamped: y = k h (1 - exp(-D w0 t)(cos wd t + D/sqrt(1 - D^2) sin wd t)) (Ogata
        # sect. 5-3, eq. 5-10).
        check(f"PT2({t})", row["y2"], k2 * h * (1 - math.exp(-D * w0 * t) * (math.cos(wd * t) + D / math.sqrt(1 - D ** 2) * math.sin(wd * t))), 1e-6 * k2 * h)
        # Integrator: y = y0 + k h t.
        check(f"Integrator({t})", row["yi"], yi0 + ki * h * t, 1e-6 * ki * h)
        # Limiter of the ramp -1 + rate t: min(max(u, uMin), uMax).
        u = -1 + rate * t
        check(f"ramp({t})", row["u_lim"], u, 1e-6 * rate)
        check(f"Limiter({t})", row["y_lim"], min(max(u, uMin), uMax), 1e-6 * rate)
        # PI, LimitedPI within its limits: y = k h (1 + t/Ti) (+ u_ff). LimitedPI in its limit
        # (k h > yMax from t = 0): y = yMax, and the back-calculation (Astrom and Hagglund, Advanced
        # PID Control, 2006, sect. 3.5) x' = h/Ti + (yMax - k (h + x))/(k Tt), Tt = 0.9 Ti, gives
        # x = x_inf (1 - exp(-t/Tt)), x_inf = yMax/k - h + Tt h/Ti (with k (h + x_inf) > yMax: it stays
        # in the limit).
        check(f"PI({t})", row["y_pi"], kc * h * (1 + t / Ti), 1e-6 * kc * h)
        check(f"LimitedPI linear({t})", row["y_lin"], kc * h * (1 + t / Ti) + u_ff, 1e-6 * kc * h)
        Tt = 0.9 * Ti
        x_inf = yMax / kc - h + Tt * h / Ti
        check(f"LimitedPI saturated y({t})", row["y_sat"], yMax, 1e-9)
        check(f"LimitedPI saturated x({t})", row["x_sat"], x_inf * (1 - math.exp(-t / Tt)), 1e-6 * abs(x_inf))
    if max(r["y2"] for r in rows) <= k2 * h:
        sys.exit("PT2 with D < 1 must overshoot")
    return len(rows)


def discrete_pi(vmtc, tmp):
    # Reference: the exact discrete-time recursion of the sampled loop (K. J. Astrom and
    # B. Wittenmark, Computer-Controlled Systems, 3rd ed. 1997, sect. 2.3: zero-order-hold sampling
    # of a first-order plant, x(t) = kp u_k + (x_k - kp u_k) exp(-(t - t_k)/Tp) between samples) and of
    # the backward-Euler PI of VMT.Control.Discrete.PI (x_k = x_{k-1} + Ts/Ti e_k, u_k = k (e_k + x_k))
    # with samples at t_k = k Ts.
    r, Ts, kp, Ti, Tp, kplant = 1.0, 0.05, 1.2, 0.3, 0.4, 2.0
    hold_start = 0.01
    rows = simulate(vmtc, tmp, "DiscretePI")
    n = int(round(rows[-1]["time"] / Ts)) + 1
    xs, us, integral, x = [], [], 0.0, 0.0
    for _ in range(n + 1):
        e = r - x
        integral += Ts / Ti * e
        u = kp * (e + integral)
        xs.append(x)
        us.append(u)
        x = kplant * u + (x - kplant * u) * math.exp(-Ts / Tp)
    for i, row in enumerate(rows):
        t = row["time"]
        # At an event the results hold two rows: the values before it, then after it. The held
        # signals below are compared with their left limit in the first.
        limit = t - 1e-9 if i + 1 < len(rows) and rows[i + 1]["time"] == t else t
        k = int(math.floor(t / Ts + 1e-9))
        tau = t - k * Ts
        check(f"x({t})", row["x"], kplant * us[k] + (xs[k] - kplant * us[k]) * math.exp(-tau / Tp), 1e-6)
        if tau > 1e-9:  # at a sample instant of the PI the row before the event holds u_(k-1): skipped
            check(f"u({t})", row["u"], us[k], 1e-6)
        # ZeroOrderHold of the ramp t with samples at hold_start + j Ts: the last sampled time,
        # 0 (y_start) before the first sample.
        z = 0.0 if limit < hold_start else hold_start + math.floor((limit - hold_start) / Ts + 1e-9) * Ts
        check(f"z({t})", row["z"], z, 1e-6)
        # Discrete.P (k = 2.5, period 0.045 s from 0.016 s, y_start = -1): k times the last sampled
        # time. No sample falls on an output time 0.0125 i: that needs 1.28 + 3.6 j to be a whole
        # number, i.e. 15 j = 18 (mod 25), which has no solution; the nearest are 1 ms apart.
        zp = -1.0 if limit < 0.016 else 2.5 * (0.016 + math.floor((limit - 0.016) / 0.045 + 1e-9) * 0.045)
        check(f"zp({t})", row["zp"], zp, 1e-6)
    return len(rows)


def double_s(h, vmax, amax, jmax):
    """Segment times of a rest-to-rest double-S (7-segment) profile of length h > 0, following
    L. Biagiotti and C. Melchiorri, Trajectory Planning for Automation and Robotics, Springer 2008,
    sect. 3.4 (eqs. 3.19 and 3.24-3.26 with v0 = v1 = 0, so Ta = Td and Tj1 = Tj2 = Tj). Returns
    (Tj, Ta, Tv, vlim, alim): Tj the jerk phase, Ta the whole acceleration phase (B&M's Ta), Tv the
    cruise phase."""
    if vmax * jmax >= amax ** 2:  # eq. 3.19: amax is reached
        Tj = amax / jmax
        Ta = Tj + vmax / amax
    else:  # amax is not reached
        Tj = math.sqrt(vmax / jmax)
        Ta = 2 * Tj
    Tv = h / vmax - Ta  # eq. 3.24 with v0 = v1 = 0
    if Tv <= 0:  # vmax is not reached: eqs. 3.25-3.26
        Tv = 0.0
        Tj = amax / jmax
        delta = amax ** 4 / jmax ** 2 + 4 * amax * h
        Ta = (amax ** 2 / jmax + math.sqrt(delta)) / (2 * amax)
        if Ta < 2 * Tj:
            # amax is not reached either: B&M lower amax step by step until Ta >= 2 Tj; the limit
            # Ta = 2 Tj of that iteration has h = 2 jmax Tj^3 (no constant-acceleration phase).
            Tj = (h / (2 * jmax)) ** (1 / 3)
            Ta = 2 * Tj
    alim = jmax * Tj
    vlim = (Ta - Tj) * alim  # eq. 3.23 with v0 = 0
    return Tj, Ta, Tv, vlim, alim


def double_s_eval(t, h, Tj, Ta, Tv, vlim, alim, jmax):
    """Position, velocity, acceleration of the profile at time t from its start (B&M eq. 3.30,
    v0 = v1 = 0, q0 = 0, q1 = h), segment by segment without using the symmetry."""
    T = 2 * Ta + Tv
    if t <= 0:
        return 0.0, 0.0, 0.0
    if t < Tj:
        return jmax * t ** 3 / 6, jmax * t ** 2 / 2, jmax * t
    if t < Ta - Tj:
        return alim / 6 * (3 * t ** 2 - 3 * Tj * t + Tj ** 2), alim * (t - Tj / 2), alim
    if t < Ta:
        u = Ta - t
        return vlim * Ta / 2 - vlim * u + jmax * u ** 3 / 6, vlim - jmax * u ** 2 / 2, jmax * u
    if t < Ta + Tv:
        return vlim * Ta / 2 + vlim * (t - Ta), vlim, 0.0
    Td = Ta
    if t < T - Td + Tj:
        u = t - T + Td
        return h - vlim * Td / 2 + vlim * u - jmax * u ** 3 / 6, vlim - jmax * u ** 2 / 2, -jmax * u
    if t < T - Tj:
        u = t - T + Td
        return h - vlim * Td / 2 + vlim * u - alim / 6 * (3 * u ** 2 - 3 * Tj * u + Tj ** 2), vlim - alim * (u - Tj / 2), -alim
    if t < T:
        u = T - t
        return h - jmax * u ** 3 / 6, jmax * u ** 2 / 2, -jmax * u
    return h, 0.0, 0.0


SCURVE_CASES = {  # as in tests/e2e/library/SCurveCases.mo: L, V, A, J, s_start, startTime
    "cruise": (0.5, 1, 10, 200, 0, 0.02),
    "flagship": (0.1, 1, 10, 200, 0, 0.02),
    "lowJerk": (0.05, 0.2, 10, 200, 0.01, 0.0),
    "short": (-0.01, 1, 10, 200, 0.2, 0.05),
}


def scurve(vmtc, tmp):
    # Reference: double_s / double_s_eval above (Biagiotti and Melchiorri 2008, sect. 3.4; negative
    # moves by the sign transformation of sect. 3.4.2). The outputs are algebraic functions of time
    # without a solver error, so they are compared to 1e-9 (17 significant digits are written).
    rows = simulate(vmtc, tmp, "SCurveCases")
    for name, (L, V, A, J, s0, t0) in SCURVE_CASES.items():
        sign = 1 if L > 0 else -1
        Tj, Ta, Tv, vlim, alim = double_s(abs(L), V, A, J)
        T = 2 * Ta + Tv
        first = rows[0]
        check(f"{name}: jerk time Tj", first[f"{name}_Tj"], Tj, 1e-12)
        check(f"{name}: constant-acceleration time", first[f"{name}_Ta"], Ta - 2 * Tj, 1e-12)
        check(f"{name}: cruise time Tv", first[f"{name}_Tv"], Tv, 1e-12)
        check(f"{name}: duration T", first[f"{name}_T"], T, 1e-12)
        check(f"{name}: peak velocity", first[f"{name}_Vr"], vlim, 1e-12)
        check(f"{name}: peak acceleration", first[f"{name}_Ar"], alim, 1e-12)
        for row in rows:
            s, v, a = double_s_eval(row["time"] - t0, abs(L), Tj, Ta, Tv, vlim, alim, J)
            check(f"{name}: s({row['time']})", row[f"{name}_s"], s0 + sign * s, 1e-9)
            check(f"{name}: v({row['time']})", row[f"{name}_v"], sign * v, 1e-9)
            check(f"{name}: a({row['time']})", row[f"{name}_a"], sign * a, 1e-9)
        # Limits and peaks over the samples: |v| <= V, |a| <= A, |jerk| <= J (difference quotient of a
        # between samples); the sampled peaks reach the closed-form peaks (vlim within J dt^2, alim
        # and J exactly on the plateaus), and the move ends at s_start + L.
        dt = rows[1]["time"] - rows[0]["time"]
        vs = [abs(r[f"{name}_v"]) for r in rows]
        acc = [r[f"{name}_a"] for r in rows]
        jerk = [abs(a1 - a0) / dt for a0, a1 in zip(acc, acc[1:])]
        if max(vs) > V * (1 + 1e-12) or max(map(abs, acc)) > A * (1 + 1e-12) or max(jerk) > J * (1 + 1e-6):
            sys.exit(f"{name}: a limit is exceeded")
        check(f"{name}: sampled peak velocity", max(vs), vlim, J * dt ** 2)
        check(f"{name}: sampled peak acceleration", max(map(abs, acc)), alim, J * dt)
        check(f"{name}: sampled peak jerk", max(jerk), J, 1e-6 * J)
        check(f"{name}: final position", rows[-1][f"{name}_s"], s0 + L, 1e-12)
    # The closed forms of FACTS/B&M for the case with both limits reached: T = L/V + V/A + A/J.
    L, V, A, J = SCURVE_CASES["cruise"][:4]
    check("cruise: T = L/V + V/A + A/J", rows[0]["cruise_T"], L / V + V / A + A / J, 1e-12)
    return len(rows)


def prescribed_motion(vmtc, tmp):
    # Translational.Position driven by the S-curve moves a free mass: index reduction differentiates
    # the setpoint (if-expressions) twice. Reference: the double-S profile of Biagiotti and
    # Melchiorri (double_s_eval above) for s, v, a, and Newton's law for the source's cut force
    # (the mass needs m a, the source's flange takes -m a). The derivatives are symbolic, so 1e-9 as
    # the S-curve, 1e-6 of m A for the force.
    m, L, V, A, J, t0 = 3.0, 0.1, 1, 10, 200, 0.01
    Tj, Ta, Tv, vlim, alim = double_s(L, V, A, J)
    rows = simulate(vmtc, tmp, "PrescribedMotion")
    for row in rows:
        s, v, a = double_s_eval(row["time"] - t0, L, Tj, Ta, Tv, vlim, alim, J)
        check(f"s({row['time']})", row["s"], s, 1e-9)
        check(f"v({row['time']})", row["v"], v, 1e-9)
        check(f"a({row['time']})", row["a"], a, 1e-9)
        check(f"f({row['time']})", row["f"], -m * a, 1e-6 * m * A)
    return len(rows)


def notch(vmtc, tmp):
    # Not registered in ctest yet: vmtc rejects Notch's initial equations x1 = 0, x2 = 0 (U002, the
    # literal-zero case of "state = parameter expression"; docs/library.md, limits). Reference: the
    # transfer function (s^2 + 2 Dz w0 s + w0^2)/(s^2 + 2 Dp w0 s + w0^2) from rest in scipy's own
    # state-space realization (signal.tf2ss, solved by solve_ivp at rtol 1e-11; 1e-5 of the input
    # amplitude), and its steady-state gain Dz/Dp at w0
    # (|H(j w0)| = (2 Dz w0^2)/(2 Dp w0^2)); after 0.3 s (the transient decays with Dp w0 >= 157 1/s)
    # the amplitude of the output at f0 is Dz/Dp, and at half the notch frequency |H| of the formula.
    from scipy import signal
    from scipy.integrate import solve_ivp
    import numpy
    f0, Dz, Dp = 50.0, 0.02, 0.5
    rows = simulate(vmtc, tmp, "NotchFilter")
    t = numpy.array([r["time"] for r in rows])
    u = numpy.sin(2 * math.pi * f0 * t)
    for name, f in (("y0", f0), ("y1", 2 * f0)):
        w0 = 2 * math.pi * f
        A, B, C, D = signal.tf2ss([1, 2 * Dz * w0, w0 ** 2], [1, 2 * Dp * w0, w0 ** 2])
        sol = solve_ivp(lambda tt, x: A @ x + B[:, 0] * math.sin(2 * math.pi * f0 * tt), (0, t[-1]), [0.0, 0.0],
                        t_eval=t, rtol=1e-11, atol=1e-13)
        y = C[0] @ sol.y + D[0, 0] * u
        for r, ref in zip(rows, y):
            check(f"{name}({r['time']})", r[name], ref, 1e-5)
        w = 2 * math.pi * f0
        gain = abs(complex(w0 ** 2 - w ** 2, 2 * Dz * w0 * w) / complex(w0 ** 2 - w ** 2, 2 * Dp * w0 * w))
        amplitude = max(abs(r[name]) for r in rows if r["time"] >= 0.3)
        check(f"{name}: steady amplitude", amplitude, gain, 1e-3)
    check("gain at f0 = Dz/Dp", abs(complex(0, 2 * Dz) / complex(0, 2 * Dp)), Dz / Dp, 1e-12)
    return len(rows)


def motor_limit(vmtc, tmp):
    # Reference: the ideal current loop and force limit of VMT.Drives.LinearMotor as specified in
    # docs/library.md (F = min(max(command, -F_max), F_max), i = F/kF; with currentCommand the force
    # is kF times the current command) and Newton's law a = F/m for the free slide.
    kF, F_max, rate, m = 120.0, 3000.0, 2e4, 50.0
    rows = simulate(vmtc, tmp, "MotorLimit")
    clip = lambda x: min(max(x, -F_max), F_max)
    for row in rows:
        t = row["time"]
        command = -5000 + rate * t
        check(f"F_cmd({t})", row["F_cmd"], command, 1e-6 * F_max)
        check(f"F({t})", row["F"], clip(command), 1e-6 * F_max)
        check(f"i({t})", row["i"], clip(command) / kF, 1e-6 * F_max / kF)
        check(f"a({t})", row["a"], clip(command) / m, 1e-6 * F_max / m)
        check(f"F2({t})", row["F2"], clip(kF * command / 80), 1e-6 * F_max)
        check(f"a2({t})", row["a2"], clip(kF * command / 80) / m, 1e-6 * F_max / m)
    return len(rows)


def cascade(vmtc, tmp):
    # Reference: steady state of the cascade (FACTS/CNC axis control; e.g. Y. Altintas,
    # Manufacturing Automation, 2nd ed. 2012, ch. 6): a P position loop with gain Kv_SI around a
    # velocity loop with integral action follows a ramp of speed v0 with the error v0/Kv_SI without
    # velocity feedforward and with zero error with full velocity feedforward; the integral action
    # rejects a constant load force, so a held position has zero error. Kv = 2 (m/min)/mm =
    # 2*1000/60 1/s. Checked at the end (t = 1 s, 30 position-loop time constants) to 0.1 um.
    v0, Kv_SI = 0.1, 2 * 1000 / 60
    rows = simulate(vmtc, tmp, "CascadeSteadyState")
    end, before = rows[-1], rows[-101]
    check("ramp without feedforward: e = v0/Kv", end["withoutFeedforward.e"], v0 / Kv_SI, 1e-7)
    check("ramp with feedforward: e = 0", end["withFeedforward.e"], 0.0, 1e-7)
    check("held position against a load: e = 0", end["hold.e"], 0.0, 1e-7)
    check("ramp speed (no feedforward)", end["withoutFeedforward.v"], v0, 1e-6)
    check("ramp speed (feedforward)", end["withFeedforward.v"], v0, 1e-6)
    check("settled: e(0.9 s) = e(1 s)", before["withoutFeedforward.e"], end["withoutFeedforward.e"], 1e-7)
    # The current setpoint filters and the current loop have unit static gain: the same steady
    # states with all three switched on.
    check("filtered, no feedforward: e = v0/Kv", end["filteredWithoutFeedforward.e"], v0 / Kv_SI, 1e-7)
    check("filtered, feedforward: e = 0", end["filtered.e"], 0.0, 1e-7)
    check("filtered ramp speed", end["filtered.v"], v0, 1e-6)
    return len(rows)


def current_loop(vmtc, tmp):
    # Reference: PI with Ti = T_el on the winding's lag 1/(1 + s T_el) closes to 1/(1 + s T_el/Kp)
    # (pole-zero cancellation): a 100 N step at t0 is followed by 100 (1 - exp(-(t - t0) Kp/T_el)).
    T_el, Kp, t0, height = 2e-3, 10.0, 0.01, 100.0
    rows = simulate(vmtc, tmp, "CurrentLoopStep")
    count = 0
    for row in rows:
        t = row["time"]
        expected = height * (1 - math.exp(-(t - t0) * Kp / T_el)) if t > t0 else 0.0
        if abs(row["currentLoop.y"] - expected) > 1e-6 * height:
            sys.exit(f"current loop at t = {t}: {row['currentLoop.y']!r}, closed form {expected!r}")
        count += 1
    return count


def fast_axis_move(vmtc, tmp):
    # The flagship examples/FastAxisMove with and without feedforward (the e2e case fast_axis_move
    # checks its peak following error against the VMT paper's ~30 um). References:
    # - without feedforward the position loop needs the error v/Kv_SI to command the speed v (FACTS,
    #   CNC axis control: e = v/Kv), so the peak error is close to Vr/Kv_SI and not above it by more
    #   than the lag of the velocity loop: band 0.8..1.05 of Vr/Kv_SI (Vr from the closed-form
    #   double_s above, Kv = 3 (m/min)/mm = 50 1/s);
    # - both motors get half of the force command (forceSplit k = 0.5): equal forces at every point;
    # - Newton's law for the 200 kg slide: the peak total force is at least m Ar and at most
    #   m Ar + d_guide Vr (viscous guide friction) plus 3 % for the slide's vibration: band
    #   1..1.15 of m Ar.
    m, d_guide, Kv_SI = 200.0, 300.0, 3 * 1000 / 60
    Tj, Ta, Tv, vlim, alim = double_s(0.1, 1, 10, 200)
    model = os.path.join(HERE, "..", "..", "examples", "FastAxisMove", "FastAxisMove.mo")
    runs = {}
    for label, options in (("feedforward", []), ("none", ["-p", "controller.velocityFeedforward=0", "-p", "controller.accelerationFeedforward=0"])):
        os.makedirs(os.path.join(tmp, label))
        runs[label] = run_model(vmtc, os.path.join(tmp, label), "FastAxisMove", options, [model])
    peak_none = max(abs(r["followingError"]) for r in runs["none"])
    if not 0.8 * vlim / Kv_SI <= peak_none <= 1.05 * vlim / Kv_SI:
        sys.exit(f"peak following error without feedforward {peak_none * 1e3:.3f} mm is outside 0.8..1.05 of Vr/Kv = {vlim / Kv_SI * 1e3:.3f} mm")
    peak_ff = max(abs(r["followingError"]) for r in runs["feedforward"])
    if not peak_ff < 0.01 * peak_none:
        sys.exit(f"feedforward does not reduce the following error by a factor 100: {peak_ff} vs {peak_none}")
    for label, rows in runs.items():
        for r in rows:
            check(f"{label}: motorForce1 = motorForce2 ({r['time']})", r["motorForce1"], r["motorForce2"], 1e-9)
    peak_force = max(abs(r["motorForce"]) for r in runs["feedforward"])
    if not m * alim <= peak_force <= 1.15 * m * alim:
        sys.exit(f"peak motor force {peak_force:.0f} N is outside 1..1.15 of m Ar = {m * alim:.0f} N")
    return len(runs["feedforward"]) + len(runs["none"])


def spring_mass_example(vmtc, tmp):
    # VMT.Examples.SpringMass (m = 1 kg, c = 1e4 N/m, d = 20 N.s/m, released at 10 mm) against the
    # numbers its documentation states: x = x0 exp(-zeta w t)(cos wd t + zeta/sqrt(1 - zeta^2) sin wd t),
    # w = 100 rad/s (15.9 Hz), zeta = 0.1 (Rao, sect. 2.6); period 2 pi/wd from the zero crossings.
    # Run at rtol 1e-9 (the example does not set a tolerance), so 1e-5 as in `oscillators`.
    rows = run_model(vmtc, tmp, "VMT.Examples.SpringMass", ["--tolerance", "1e-9"])
    m, c, d, x0 = 1.0, 1e4, 20.0, 0.01
    w = math.sqrt(c / m)
    zeta = d / (2 * math.sqrt(c * m))
    wd = w * math.sqrt(1 - zeta ** 2)
    for r in rows:
        t = r["time"]
        check(f"SpringMass x({t})", r["positionSensor.s"], x0 * math.exp(-zeta * w * t) * (math.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2) * math.sin(wd * t)), 1e-5 * x0)
    times = [r["time"] for r in rows]
    check("SpringMass period", 2 * mean_half_period(times, [r["positionSensor.s"] for r in rows]), 2 * math.pi / wd, 1e-5 * 2 * math.pi / wd)
    return len(rows)


def gear_train_example(vmtc, tmp):
    # VMT.Examples.GearTrain: rigid-body reduction to the load shaft,
    # (J_load + ratio^2 (J_rotor + J_reflected)) w' = ratio kT i - d w, so w = 30 (1 - exp(-t/0.34 s)) rad/s
    # as its documentation states. The torsional mode of the output shaft (sqrt(c/J_red) = 397 rad/s,
    # damping ratio d/(2 sqrt(c J_red)) = 0.2 with J_red = 0.5*0.17/0.67 kg.m2) has decayed by e^-15
    # after 0.2 s, so from then on the load speed matches to 0.01 rad/s (0.03 % of 30 rad/s).
    rows = run_model(vmtc, tmp, "VMT.Examples.GearTrain", [])
    ratio, kT, i, J_load, J_rotor, J_reflected, d_bearing = 10.0, 1.2, 5.0, 0.5, 1.5e-3, 2e-4, 2.0
    tau = (J_load + ratio ** 2 * (J_rotor + J_reflected)) / d_bearing
    for r in rows:
        if r["time"] >= 0.2:
            check(f"GearTrain w({r['time']})", r["load.w"], ratio * kT * i / d_bearing * (1 - math.exp(-r["time"] / tau)), 0.01)
    return len(rows)


def pi_speed_loop_example(vmtc, tmp):
    # VMT.Examples.PISpeedLoop: in the 20 N.m torque limit the total inertia 0.01 kg.m2 accelerates at
    # 2000 rad/s2 (Newton; slope between 0.02 s and 0.05 s, to 0.1 %), and the integral action brings
    # the speed to the 100 rad/s setpoint (0.5 rad/s allowed for what is left of the transient at 0.3 s).
    rows = run_model(vmtc, tmp, "VMT.Examples.PISpeedLoop", [])
    at = lambda t: min(rows, key=lambda r: abs(r["time"] - t))
    slope = (at(0.05)["motor.w"] - at(0.02)["motor.w"]) / (at(0.05)["time"] - at(0.02)["time"])
    check("PISpeedLoop acceleration in the torque limit", slope, 20 / (2e-3 + 8e-3), 2.0)
    check("PISpeedLoop final speed", rows[-1]["motor.w"], 100.0, 0.5)
    return len(rows)

def frame_oscillator(vmtc, tmp):
    # Reference: an undamped mass on a spring, x(t) = x0 cos(sqrt(c / m) t) in each translation
    # and phi(t) = phi0 cos(sqrt(c_rot / J) t) in each rotation (the Bushing's diagonal stiffness on
    # the RigidBody's mass and principal inertias).
    rows = simulate(vmtc, tmp, "FrameOscillator")
    c, m, J = [1e6, 4e6, 9e6, 100, 200, 300], 2.0, [0.01, 0.02, 0.03]
    start = [1e-3, 2e-3, 3e-3, 0.01, 0.02, 0.03]
    for r in rows:
        t = r["time"]
        for i in range(3):
            check(f"u[{i + 1}]({t})", r[f"body.frame.u[{i + 1}]"], start[i] * math.cos(math.sqrt(c[i] / m) * t), 1e-6 * start[i])
            check(f"phi[{i + 1}]({t})", r[f"body.frame.phi[{i + 1}]"], start[3 + i] * math.cos(math.sqrt(c[3 + i] / J[i]) * t), 1e-6 * start[3 + i])
    return len(rows)


CASES = {"frame_oscillator": frame_oscillator, "oscillators": oscillators, "transmissions": transmissions, "continuous_blocks": continuous_blocks,
         "discrete_pi": discrete_pi, "scurve": scurve, "prescribed_motion": prescribed_motion, "notch": notch, "motor_limit": motor_limit, "cascade": cascade, "current_loop": current_loop,
         "fast_axis_move": fast_axis_move, "spring_mass_example": spring_mass_example,
         "gear_train_example": gear_train_example, "pi_speed_loop_example": pi_speed_loop_example}

if __name__ == "__main__":
    vmtc, case = sys.argv[1], sys.argv[2]
    EXTRA.extend(sys.argv[3:])
    with tempfile.TemporaryDirectory() as tmp:
        count = CASES[case](os.path.abspath(vmtc), tmp)
    print(f"{case}: {count} points match the reference")
