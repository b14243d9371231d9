#!/usr/bin/env python3
"""Machine mechanics (VMT.Mechanics.Frames) against independent references. Usage:
    run_mechanics.py VMTC VMT_REDUCE CASE      (CASE: one of CASES at the end)
The flexible beam is tests/mechanics/Beam.geo built by scripts/build-body (gmsh, CalculiX,
vmt-reduce); the references are closed forms and independent numpy solves."""
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np
import scipy.linalg
import scipy.optimize

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "../structure"))
from run_structure import read_super_element  # noqa: E402  (the .vmtse reader of the structure tests)

E, RHO = 210e9, 7850.0  # build-body's default steel
L, A = 1.0, 0.04        # tests/mechanics/Beam.geo
VMTC = sys.argv[1]


def check(label, actual, expected, relative):
    if not abs(actual - expected) <= relative * abs(expected):
        sys.exit(f"{label}: {actual!r} differs from the reference {expected!r} by more than {relative * 100:g} %")


def build_beam(tmp):
    interfaces = [x for k in range(11) for x in ("--interface", f"s{k}")]
    path = os.path.join(tmp, "beam.vmtse")
    run = subprocess.run([sys.executable, os.path.join(HERE, "../../scripts/build-body"), os.path.join(HERE, "Beam.geo"), *interfaces,
                          "--modes", "8", "-o", path], capture_output=True, text=True, env=dict(os.environ, VMT_REDUCE=sys.argv[2]), timeout=600)
    if run.returncode != 0:
        sys.exit(f"build-body failed:\n{run.stdout}\n{run.stderr}")
    return path


def model_with_file(tmp, source, path):
    """The model text with the super-element file bound (an external object's file is a literal)."""
    text = open(os.path.join(HERE, source)).read().replace('parameter String file "the beam\'s super-element";',
                                                            f'parameter String file = "{path}";')
    target = os.path.join(tmp, source)
    with open(target, "w") as f:
        f.write(text)
    return target


def modes(model, name, count, *options):
    run = subprocess.run([VMTC, "modes", model, "-m", name, "-n", str(count), *options], capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        sys.exit(f"vmtc modes failed:\n{run.stdout}\n{run.stderr}")
    return [float(m.group(1)) for m in re.finditer(r"^\s+\d+\s+(\S+)\s+\S+\s*$", run.stdout, re.M)]


def simulate(tmp, model, name, *options):
    """vmtc simulate to CSV: the column names and the rows (a float array)."""
    result = os.path.join(tmp, name + ".csv")
    run = subprocess.run([VMTC, "simulate", model, "-m", name, "-r", result, "--quiet", *options], capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        sys.exit(f"simulation of {name} failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")
    lines = open(result).read().split("\n")
    names = [n.strip('"') for n in lines[0].split(",")]
    return names, np.array([[float(x) for x in line.split(",")] for line in lines[1:] if line])


def final_values(tmp, model, name, *options):
    names, rows = simulate(tmp, model, name, *options)
    return dict(zip(names, rows[-1]))


def simply_supported_with_mass(mass, position):
    """The lowest frequency [Hz] of an Euler-Bernoulli simply supported beam carrying a point mass:
    the root of 1 = M w^2 sum_n phi_n(a)^2 / (w_n^2 - w^2) below w_1 (the receptance of the beam at a
    by its modal series, phi_n = sqrt(2 / (rho A L)) sin(n pi a / L); Timoshenko & Young, Vibration
    Problems in Engineering, the beam with a concentrated mass)."""
    bending, line_mass = E * A ** 4 / 12, RHO * A * A
    omega = lambda n: (n * math.pi / L) ** 2 * math.sqrt(bending / line_mass)
    receptance = lambda w: sum(2 / (line_mass * L) * math.sin(n * math.pi * position / L) ** 2 / (omega(n) ** 2 - w * w) for n in range(1, 400))
    root = scipy.optimize.brentq(lambda w: 1 - mass * w * w * receptance(w), 1e-6, omega(1) * (1 - 1e-12))
    return root / (2 * math.pi), omega(1) / (2 * math.pi)


def moving_mass(tmp):
    # A 5 kg mass on a skate along the simply supported 1 m beam (12.56 kg): the first bending
    # frequency at 5 positions (at track nodes and between them) against the point mass on an
    # Euler-Bernoulli beam. The solid FE beam is itself 1.7 % stiffer than Euler-Bernoulli (rigid
    # cross-sections every 0.1 m, 2 x 2 hexahedra across), so the test compares f(a) / f(bare) with
    # the analytic ratio within 0.2 %, f(bare) from an independent eigensolve of the same
    # super-element (numpy, ends pinned), and f(a) itself with the analytic value within 2.5 %.
    path = build_beam(tmp)
    model = model_with_file(tmp, "MovingMass.mo", path)
    Kr, Mr, _ = read_super_element(path)
    held = {0, 1, 2, 3, 6 * 10 + 1, 6 * 10 + 2}  # the pin's u and torsion, the roller's uy, uz
    free = [i for i in range(Kr.shape[0]) if i not in held]
    bare = math.sqrt(scipy.linalg.eigh(Kr[np.ix_(free, free)], Mr[np.ix_(free, free)], eigvals_only=True)[0]) / (2 * math.pi)
    report = []
    for position in (0.1, 0.25, 0.5, 0.7, 0.95):
        frequency = modes(model, "MovingMass", 1, "-p", f"s0={position}")[0]
        analytic, analytic_bare = simply_supported_with_mass(5.0, position)
        check(f"f({position}) / f(bare)", frequency / bare, analytic / analytic_bare, 0.002)
        check(f"f({position})", frequency, analytic, 0.025)
        report.append(f"{position}: {frequency:.2f} Hz (analytic {analytic:.2f})")
    return f"moving_mass: bare beam {bare:.2f} Hz (Euler-Bernoulli {analytic_bare:.2f}); " + ", ".join(report)


def moving_track(tmp):
    # The track moves instead of the skate (MovingTrack.mo: the beam travels along x under a skate
    # that stays at x0 = 0.6 m): with the beam displaced by 0.1 and 0.35 m the skate is at s = 0.5
    # and 0.25 m along it, so the first bending frequency is MovingMass's at those positions (the
    # same super-element, 1e-6), and the analytic moving-mass ratio as in moving_mass (0.2 %).
    path = build_beam(tmp)
    moving, fixed = model_with_file(tmp, "MovingTrack.mo", path), model_with_file(tmp, "MovingMass.mo", path)
    Kr, Mr, _ = read_super_element(path)
    held = {0, 1, 2, 3, 6 * 10 + 1, 6 * 10 + 2}
    free = [i for i in range(Kr.shape[0]) if i not in held]
    bare = math.sqrt(scipy.linalg.eigh(Kr[np.ix_(free, free)], Mr[np.ix_(free, free)], eigvals_only=True)[0]) / (2 * math.pi)
    report = []
    for travel, position in ((0.1, 0.5), (0.35, 0.25)):
        frequency = modes(moving, "MovingTrack", 1, "-p", f"travel={travel}")[0]
        check(f"beam moved by {travel} m against the mass at {position} m", frequency, modes(fixed, "MovingMass", 1, "-p", f"s0={position}")[0],
              1e-6)
        analytic, analytic_bare = simply_supported_with_mass(5.0, position)
        check(f"f({position}) / f(bare), moving track", frequency / bare, analytic / analytic_bare, 0.002)
        report.append(f"travel {travel} m: {frequency:.2f} Hz")
    return "moving_track: " + ", ".join(report)


def carriage(tmp):
    # A rigid carriage (m = 200 kg, I = diag(8, 12, 15) kg m2) on four skates at (+-0.3, +-0.25, 0) m
    # from its centre of mass with ky = 2e8, kz = 4e8 N/m, held along x by 1e7 N/m: the six
    # rigid-body frequencies of the closed forms sqrt(k / m) / 2 pi, on bushings and on guideway
    # sliders along rigid rails, within 1e-6.
    m, (Ixx, Iyy, Izz), a, b, ky, kz, kx = 200.0, (8.0, 12.0, 15.0), 0.3, 0.25, 2e8, 4e8, 1e7
    closed = sorted(math.sqrt(k) / (2 * math.pi) for k in (kx / m, 4 * ky / m, 4 * kz / m, 4 * kz * b * b / Ixx, 4 * kz * a * a / Iyy,
                                                           4 * ky * a * a / Izz))
    model = os.path.join(HERE, "Carriage.mo")
    for name in ("Carriage", "CarriageOnSliders"):
        computed = modes(model, name, 6)
        for k, (f, reference) in enumerate(zip(computed, closed)):
            check(f"{name} mode {k + 1}", f, reference, 1e-6)
    return "carriage: " + ", ".join(f"{f:.2f}" for f in closed) + " Hz on bushings and on sliders"


def energy(tmp):
    # The undamped mass sliding freely along the flexible beam (0.5 m/s from s = 0.3 m) while the
    # two vibrate (it starts with 0.02 m/s across the beam): the total energy, summed here from the
    # results (the beam's [v; qd]' M [v; qd] / 2 + [x; q]' K [x; q] / 2 from the .vmtse matrices, the
    # mass's kinetic energy, the contacts' c r^2 / 2), stays constant to 1e-3 of the vibration energy over
    # 0.4 s, while the skate passes four track nodes.
    path = build_beam(tmp)
    model = model_with_file(tmp, "SlidingMass.mo", path)
    names, rows = simulate(tmp, model, "SlidingMass", "--stop-time", "0.4", "--interval", "1e-3", "--tolerance", "1e-9", "--vars",
                           r"time|beam\.(x|v|q|qd)\[.*|carried\.(v|w)\[.*|skate\.(r|s)\b.*")
    column = lambda pattern: rows[:, [i for i, n in enumerate(names) if re.fullmatch(pattern, n)]]
    Kr, Mr, _ = read_super_element(path)
    n = 66
    coordinates = np.hstack([column(rf"beam\.x\[{i + 1}\]") for i in range(n)] + [column(rf"beam\.q\[{k + 1}\]") for k in range(8)])
    rates = np.hstack([column(rf"beam\.v\[{i + 1}\]") for i in range(n)] + [column(rf"beam\.qd\[{k + 1}\]") for k in range(8)])
    beam = 0.5 * np.einsum("ti,ij,tj->t", rates, Mr, rates) + 0.5 * np.einsum("ti,ij,tj->t", coordinates, Kr, coordinates)
    mass, inertia = 5.0, 5.0 * 1e-4
    carried = 0.5 * mass * np.sum(column(r"carried\.v\[\d\]") ** 2, axis=1) + 0.5 * inertia * np.sum(column(r"carried\.w\[\d\]") ** 2, axis=1)
    c = np.array([0, 1e10, 1e10, 1e8, 1e8, 1e8])
    contact = 0.5 * (column(r"skate\.r\[\d\]") ** 2) @ c
    total = beam + carried + contact
    travelled = column(r"skate\.s")[:, 0]
    if travelled[-1] < 0.49:
        sys.exit(f"the skate reached s = {travelled[-1]} m, not 0.5 m")
    # Against the vibration's share of it: the axial motion's kinetic energy alone is constant.
    vibration = np.max(total - 0.5 * mass * column(r"carried\.v\[1\]")[:, 0] ** 2)
    drift = np.max(np.abs(total - total[0]))
    if drift > 1e-3 * vibration:
        sys.exit(f"the total energy drifts by {drift:.3g} J, more than 1e-3 of the vibration energy {vibration:.3g} J")
    return f"energy: {total[0]:.6g} J conserved to {drift:.2g} J (vibration energy {vibration:.3g} J) while the skate went 0.3 -> {travelled[-1]:.3f} m"


def beyond_track(tmp):
    # Sliding on past the beam's end (s = 1 m) is a run-time error that names the skate and its
    # position, and the results up to it are kept.
    path = build_beam(tmp)
    model = model_with_file(tmp, "SlidingMass.mo", path)
    result = os.path.join(tmp, "off.csv")
    run = subprocess.run([VMTC, "simulate", model, "-m", "SlidingMass", "-r", result, "--quiet", "--stop-time", "0.2", "-p", "skate.s0=0.97",
                          "--vars", "time|skate.s"],
                         capture_output=True, text=True, timeout=600)
    message = re.search(r"SlidingMass.skate: the moving node at s = (\S+) m has left its track \[0, 1\] m", run.stderr)
    if run.returncode == 0 or not message:
        sys.exit(f"exit {run.returncode}, {run.stderr!r}: expected a failure naming the skate and its position")
    position = float(message.group(1))
    if not 1.0 <= position < 1.01:
        sys.exit(f"the failure reports s = {position}, expected just beyond 1 m")
    last = [float(x) for x in open(result).read().split("\n")[-2].split(",")]
    if not 0.99 < last[1] <= position:
        sys.exit(f"the results end at s = {last[1]}, not just before the failure")
    return f"beyond_track: stopped at s = {position} m with the results kept up to t = {last[0]} s"


def motor_on_bed(tmp):
    # A linear motor pushes a carriage with 1000 N against a 1e7 N/m holding spring; its magnet
    # track is the flexible bed's axis, so the bed takes -1000 N at the carriage's position
    # s = 0.5 m, and a ruler reads the carriage against the bed under it. References (statics,
    # after 0.3 s of damped motion): the carriage at F / k = 100 um; the bed's axial displacement at
    # s from an independent static solve of the same super-element (numpy: Kbb~ with the pin's
    # DOFs removed, -F at node 6; static condensation is exact for loads at retained nodes), and
    # against a bar F s / (E A) within 6 % (the FE bar is 4.4 % stiffer: the rigid ties of its
    # cross-sections every 0.1 m hold their Poisson contraction); the ruler = carriage - bed, to 1e-4.
    path = build_beam(tmp)
    model = model_with_file(tmp, "MotorOnBed.mo", path)
    last = final_values(tmp, model, "MotorOnBed", "--stop-time", "0.3", "--interval", "0.1", "--tolerance", "1e-8", "--vars",
                        r"time|carriage\.frame\.u\[1\]|ruler\.s|magnets\.flange\.s")
    force, hold = 1000.0, 1e7
    check("carriage displacement against F / k", last["carriage.frame.u[1]"], force / hold, 1e-5)
    _, _, Kbb = read_super_element(path)
    held = {0, 1, 2, 3, 6 * 10 + 1, 6 * 10 + 2}
    free = [i for i in range(Kbb.shape[0]) if i not in held]
    load = np.zeros(Kbb.shape[0]); load[6 * 5] = -force
    static = np.zeros(Kbb.shape[0]); static[free] = np.linalg.solve(Kbb[np.ix_(free, free)], load[free])
    check("bed displacement under the carriage against the static solve", last["magnets.flange.s"], static[6 * 5], 1e-3)
    check("bed displacement against the bar F s / (E A)", last["magnets.flange.s"], -force * 0.5 / (E * A * A), 0.06)
    check("ruler against carriage - bed", last["ruler.s"], last["carriage.frame.u[1]"] - last["magnets.flange.s"], 1e-4)
    return (f"motor_on_bed: carriage {last['carriage.frame.u[1]'] * 1e6:.4f} um, bed {last['magnets.flange.s'] * 1e6:.4f} um "
            f"(static solve {static[30] * 1e6:.4f}, bar {-force * 0.5 / (E * A * A) * 1e6:.4f}), ruler {last['ruler.s'] * 1e6:.4f} um")


def two_mass_frequencies(M, K):
    """The two natural frequencies [Hz] of M x'' + K x = 0 for 2 x 2 M and diagonal K, from the
    characteristic quadratic det(K - w^2 M) = 0 (closed form)."""
    a = M[0][0] * M[1][1] - M[0][1] * M[1][0]
    b = -(K[0] * M[1][1] + K[1] * M[0][0])
    c = K[0] * K[1]
    roots = [(-b - s * math.sqrt(b * b - 4 * a * c)) / (2 * a) for s in (1, -1)]
    return [math.sqrt(w2) / (2 * math.pi) for w2 in roots]


def drive_supports(tmp):
    # Housings on compliant supports (tests/mechanics/DriveSupports.mo). Statics (damped, 1 s): the
    # gear's and the stator's reactions add up to minus the transmitted torque on the housing,
    # phi_housing = -n tau / kh, while the load turns by n tau / k2; the rack's bed is pushed by
    # tau / r and the pinion's carriage by -tau / r (x = F / k). Dynamics (undamped): vmtc modes
    # against the 2-DOF closed forms, gear: coordinates (phi_h, phi_2), phi_1 = n phi_2 - (n - 1) phi_h,
    # M = [[Jh + J1 (n - 1)^2, -J1 n (n - 1)], [-J1 n (n - 1), J2 + J1 n^2]], K = diag(kh, k2);
    # rack: (x_bed, x_carriage), phi = (x_bed - x_carriage) / r, M = [[mb + J/r^2, -J/r^2], [-J/r^2, mc + J/r^2]].
    model = os.path.join(HERE, "DriveSupports.mo")
    def final(name, variables, *options):
        last = final_values(tmp, model, name, "--stop-time", "1", "--interval", "0.5", "--tolerance", "1e-8", *options)
        return [last[v] for v in variables]
    tau, n, J1, J2, Jh, k2, kh = 10.0, 5.0, 2e-3, 0.4, 0.05, 4e4, 1e5
    housing, load = final("GearOnHousing", ["housing.phi", "load.phi"])
    check("housing angle against -n tau / kh", housing, -n * tau / kh, 1e-5)
    check("load angle against n tau / k2", load, n * tau / k2, 1e-5)
    undamped = ["-p", "shaft.d=0", "-p", "mount.d=0"]
    gear = two_mass_frequencies([[Jh + J1 * (n - 1) ** 2, -J1 * n * (n - 1)], [-J1 * n * (n - 1), J2 + J1 * n * n]], [kh, k2])
    for k, (f, reference) in enumerate(zip(modes(model, "GearOnHousing", 2, *undamped), gear)):
        check(f"gear on its housing, mode {k + 1}", f, reference, 1e-6)
    r, J, mc, kc, mb, kb = 0.04, 5e-3, 300.0, 2e7, 1500.0, 5e7
    bed, carriage = final("RackOnBed", ["bed.s", "carriage.s"])
    check("bed displacement against (tau / r) / kb", bed, tau / r / kb, 1e-5)
    check("carriage displacement against -(tau / r) / kc", carriage, -tau / r / kc, 1e-5)
    rack = two_mass_frequencies([[mb + J / r ** 2, -J / r ** 2], [-J / r ** 2, mc + J / r ** 2]], [kb, kc])
    for k, (f, reference) in enumerate(zip(modes(model, "RackOnBed", 2, "-p", "carriageSupport.d=0", "-p", "foundation.d=0"), rack)):
        check(f"rack and pinion, mode {k + 1}", f, reference, 1e-6)
    # The ball screw's axial stiffness where the nut is (ScrewPositions): the table's frequency
    # sqrt(k / m) / 2 pi with 1/k = 1/c_axial + (L0 + travel)/EA + 1/(c_torsion (2 pi / lead)^2).
    screw = []
    for travel in (0.1, 0.7):
        k = 1 / (1 / 4e8 + (0.1 + travel) / (2.1e11 * 8e-4) + 1 / (2e4 * (2 * math.pi / 0.02) ** 2))
        frequency = modes(model, "ScrewPositions", 1, "-p", f"travel={travel}")[0]
        check(f"table on the ball screw at {travel} m", frequency, math.sqrt(k / 400) / (2 * math.pi), 1e-6)
        screw.append(frequency)
    return (f"drive_supports: housing {housing:.6g} rad (reference {-n * tau / kh:.6g}), modes {gear[0]:.2f}, {gear[1]:.2f} Hz; "
            f"bed {bed:.6g} m, carriage {carriage:.6g} m, modes {rack[0]:.2f}, {rack[1]:.2f} Hz; "
            f"ball screw table {screw[0]:.2f} Hz at 0.1 m, {screw[1]:.2f} Hz at 0.7 m")


def spindle(tmp):
    # tests/mechanics/SpindleTest.mo. Run-up in the torque limit: w = (tau_max / J) t = 3000 t rad/s
    # at t = 0.2 s, and the stator's reaction -tau_max on the mount: phi_z = -tau_max / c_rot =
    # -3e-5 rad (quasi-static: the mount's time constant d / c is 1 ms); the speed reaches the
    # 1000 rad/s command. Tool: the tip under 100 N, -50 N deflects by F / cTool = 10, -2.5 um.
    model = os.path.join(HERE, "SpindleTest.mo")
    names, rows = simulate(tmp, model, "SpindleRunUp", "--vars", r"time|spindle\.w|mount\.frame\.phi\[3\]")
    at = lambda time: dict(zip(names, min(rows, key=lambda r: abs(r[0] - time))))
    check("speed at 0.2 s in the torque limit", at(0.2)["spindle.w"], 3000 * 0.2, 1e-4)
    check("mount rotation against -tau_max / c", at(0.2)["mount.frame.phi[3]"], -30 / 1e6, 1e-4)
    check("final speed", at(1.0)["spindle.w"], 1000, 1e-5)
    tip = final_values(tmp, model, "ToolDeflection", "--vars", r"time|spindle\.tip\.u\[.\]")
    check("tool tip deflection in x", tip["spindle.tip.u[1]"], 100 / 1e7, 1e-6)
    check("tool tip deflection in y", tip["spindle.tip.u[2]"], -50 / 2e7, 1e-6)
    return (f"spindle: {at(0.2)['spindle.w']:.3f} rad/s at 0.2 s (3000 t: 600), mount {at(0.2)['mount.frame.phi[3]']:.4g} rad, "
            f"tool tip {tip['spindle.tip.u[1]'] * 1e6:.4f}, {tip['spindle.tip.u[2]'] * 1e6:.4f} um")



def hammer_accelerometer(tmp):
    # VMT.Mechanics.Frames.HammerImpact and Accelerometer on HammerOnMass.mo (m on k, undamped):
    # the acceleration a = (F - k y) / m with y from Duhamel's integral
    # y(t) = 1 / (m w) int F(tau) sin(w (t - tau)) dtau (scipy quad), for a rectangular and a
    # half-sine pulse, within 1e-5 of the peak; the force pulse itself exactly.
    import scipy.integrate
    model = os.path.join(HERE, "HammerOnMass.mo")
    m, k, F0, T, t0 = 2.0, 8e5, 100.0, 1e-3, 0.01
    w = math.sqrt(k / m)
    report = []
    for half_sine in (False, True):
        pulse = (lambda tau: F0 * math.sin(math.pi * (tau - t0) / T)) if half_sine else (lambda tau: F0)
        force = lambda t: pulse(t) if t0 <= t < t0 + T else 0.0
        names, rows = simulate(tmp, model, "HammerOnMass", "--stop-time", "0.03", "--interval", "1e-5", "--tolerance", "1e-10", "-p",
                               f"halfSine={int(half_sine)}", "--vars", "time|a|F")
        t, a, F = (rows[:, names.index(n)] for n in ("time", "a", "F"))
        peak = 0.0
        errors = []
        for time, acceleration, f in zip(t, a, F):
            upper = min(time, t0 + T)
            y = 0.0 if upper <= t0 else scipy.integrate.quad(lambda tau: pulse(tau) * math.sin(w * (time - tau)), t0, upper, epsabs=1e-14,
                                                             epsrel=1e-12)[0] / (m * w)
            reference = (force(time) - k * y) / m
            peak = max(peak, abs(reference))
            errors.append(abs(acceleration - reference))
            if not (time == t0 or time == t0 + T) and abs(f - force(time)) > 1e-9 * F0:
                sys.exit(f"hammer force at t = {time}: {f} N, the pulse {force(time)} N")
        # at the pulse's edges the saved rows hold both sides of the jump: compare away from them
        worst = max(e for e, time in zip(errors, t) if abs(time - t0) > 1e-9 and abs(time - t0 - T) > 1e-9)
        if worst > 1e-5 * peak:
            sys.exit(f"{'half-sine' if half_sine else 'rectangular'} pulse: acceleration differs from Duhamel's by {worst} m/s2 "
                     f"(peak {peak} m/s2)")
        report.append(f"{'half-sine' if half_sine else 'rectangular'} peak {peak:.2f} m/s2, error {worst / peak:.1e}")
    return "hammer_accelerometer: " + ", ".join(report)

CASES = {"moving_track": moving_track, "spindle": spindle, "motor_on_bed": motor_on_bed, "drive_supports": drive_supports, "moving_mass": moving_mass, "carriage": carriage, "energy": energy, "beyond_track": beyond_track,
         "hammer_accelerometer": hammer_accelerometer}

if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        print(CASES[sys.argv[3]](tmp))
