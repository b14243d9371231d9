#!/usr/bin/env python3
"""The CNC interpolator (VMT.CNC.ProgramInterpolator) in simulated models. Usage:
    run_cnc.py VMTC CASE      (CASE: one of CASES at the end)
References: the closed-form radius reduction of a circle followed by first-order (P) position
loops, r (1 - 1/sqrt(1 + (v/(R Kv))^2)) (the gain of 1/(1 + s/Kv) at w = v/r), and the error
messages of a broken program; the static equilibrium of a gantry with and without cross-coupling
and the torque signs and preload twist of two motors on one rack. The setpoint's own radius (the interpolator's filters shrink it)
is checked against the filters' transfer function in FeedPlannerTest.cpp."""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VMTC = sys.argv[1]
R, FEED, KV = 0.02, 0.05, 20.0  # tests/cnc/circle.nc: R = 20 mm at F3000; CircleFollowing.Kv


def simulate(tmp, name, *options, source="CircleFollowing.mo", stop_time="9", interval="0.002"):
    """vmtc simulate in tmp (the programs are found relative to the run's directory)."""
    for program in ("circle.nc", "broken.nc", "rotary.nc"):
        shutil.copy(os.path.join(HERE, program), tmp)
    result = os.path.join(tmp, name + ".csv")
    run = subprocess.run([VMTC, "simulate", os.path.join(HERE, source), "-m", name, "--stop-time", stop_time,
                          "--interval", interval, "--tolerance", "1e-9", "-r", result, *options],
                         capture_output=True, text=True, timeout=600, cwd=tmp)
    return run, result


def simulated_rows(tmp, name, *options, **keywords):
    run, result = simulate(tmp, name, *options, **keywords)
    if run.returncode != 0:
        sys.exit(f"{name} {' '.join(options)} failed:\n{run.stdout}\n{run.stderr}")
    return rows_of(result)


def rows_of(result):
    with open(result) as f:
        reader = csv.DictReader(f)
        return [{k: float(v) for k, v in row.items()} for row in reader]


def steady(rows, column):
    # The middle circle of three, one filter length and 5/Kv after its start, is in steady state.
    values = [r[column] for r in rows if 3.6 < r["time"] < 5.6]
    return min(values), max(values)


def circle_following(tmp):
    run, result = simulate(tmp, "CircleFollowing")
    if run.returncode != 0:
        sys.exit(f"simulation failed:\n{run.stdout}\n{run.stderr}")
    rows = rows_of(result)
    setpoint_low, setpoint_high = steady(rows, "setpointRadius")
    radius_low, radius_high = steady(rows, "radius")
    r = 0.5 * (setpoint_low + setpoint_high)
    # The setpoint turns at the programmed w = v / R; the loops scale its radius r by |1/(1 + j w/Kv)|.
    expected = r / math.sqrt(1 + (FEED / (R * KV)) ** 2)
    for label, low, high, reference in (("setpoint radius", setpoint_low, setpoint_high, r), ("axis radius", radius_low, radius_high, expected)):
        if not (abs(low - reference) < 1e-8 and abs(high - reference) < 1e-8):
            sys.exit(f"{label} in [{low!r}, {high!r}], reference {reference!r}")
    error_low, error_high = steady(rows, "contourError")
    if not (abs(error_low - (R - expected)) < 1e-8 and abs(error_high - (R - expected)) < 1e-8):
        sys.exit(f"contour error in [{error_low!r}, {error_high!r}], reference R - r = {R - expected!r}")
    # The statistics sample every 1 ms; the CSV has every second sample.
    sampled = [r["contourError"] for r in rows]
    rms = math.sqrt(sum(e * e for e in sampled) / len(sampled))
    if not (max(sampled) - 1e-12 <= rows[-1]["cnc.maxContourError"] <= max(sampled) + 1e-7):
        sys.exit(f"largest contour error {rows[-1]['cnc.maxContourError']!r}, of the output points {max(sampled)!r}")
    if not abs(rows[-1]["cnc.rmsContourError"] - rms) < 0.01 * rms:
        sys.exit(f"RMS contour error {rows[-1]['cnc.rmsContourError']!r}, of the output points {rms!r}")
    print(f"P only: radius reduction {(r - 0.5 * (radius_low + radius_high)) * 1e6:.4f} um, closed form {(r - expected) * 1e6:.4f} um")

    run, result = simulate(tmp, "CircleFollowing", "-p", "velocityFeedforward=1")
    if run.returncode != 0:
        sys.exit(f"simulation with feedforward failed:\n{run.stdout}\n{run.stderr}")
    rows = rows_of(result)
    radius_low, radius_high = steady(rows, "radius")
    reduction = max(abs(r - radius_low), abs(r - radius_high))
    if not reduction < 1e-3 * (r - expected):
        sys.exit(f"with velocity feedforward the radius still shrinks by {reduction!r} m")
    print(f"velocity feedforward: radius error {reduction * 1e9:.3f} nm")


def broken_program(tmp):
    run, result = simulate(tmp, "BrokenProgram")
    expected = ["broken.nc:3: error: unsupported G code G28", "broken.nc:5: error: unsupported word 'Q'"]
    if run.returncode != 1 or any(message not in run.stderr for message in expected):
        sys.exit(f"expected exit code 1 and {expected}, got {run.returncode}:\n{run.stderr}")
    if os.path.exists(result) and len(rows_of(result)) > 0:
        sys.exit("a broken program must stop the run before the first step")
    print(run.stderr.strip())


def gantry(tmp):
    # Reference: the static equilibrium of the held gantry under a force F_d on the slave side,
    # with proportional velocity loops (Ti_v = 1e9): motor forces F1 = -Kp_v Kv x1 and
    # F2 = Kp_v (-Kv x2 + K_sync (x1 - x2)), the beam k (x1 - x2) between the sides:
    #   F1 + k (x2 - x1) = 0,  F2 + F_d + k (x1 - x2) = 0   (numpy solve, GantrySkew.mo's values).
    # With the velocity loops' integral action the skew vanishes, faster with the cross-coupling.
    Kp_v, Kv_SI, k, F_d = 5e4, 2 * 1000 / 60, 5e6, 1000.0
    skews = {}
    for K_sync in (30.0, 0.0):
        end = simulated_rows(tmp, "GantrySkew", "-p", "Ti_v=1e9", "-p", f"gantry.K_sync={K_sync}", source="GantrySkew.mo", stop_time="2",
                             interval="0.001")[-1]
        A = np.array([[-Kp_v * Kv_SI - k, k], [Kp_v * K_sync + k, -Kp_v * Kv_SI - Kp_v * K_sync - k]])
        x1, x2 = np.linalg.solve(A, [0.0, -F_d])
        for label, actual, expected in (("x1", end["x1"], x1), ("x2", end["x2"], x2), ("skew", end["skew"], x1 - x2)):
            if abs(actual - expected) > 1e-6 * abs(expected):
                sys.exit(f"K_sync = {K_sync}: static {label} {actual!r}, reference {expected!r}")
        skews[K_sync] = x1 - x2
        final = simulated_rows(tmp, "GantrySkew", "-p", f"gantry.K_sync={K_sync}", source="GantrySkew.mo", stop_time="2",
                               interval="0.001")[-1]["skew"]
        skews[f"PI {K_sync}"] = final
    if not abs(skews[30.0]) < abs(skews[0.0]):
        sys.exit(f"the cross-coupling does not reduce the static skew: {skews}")
    if not abs(skews["PI 30.0"]) < 0.2 * abs(skews["PI 0.0"]):
        sys.exit(f"with integral action the cross-coupling should remove the skew faster: {skews}")
    print(f"static skew {skews[0.0] * 1e6:.3f} um without cross-coupling, {skews[30.0] * 1e6:.3f} um with; after 2 s with PI loops "
          f"{skews['PI 0.0'] * 1e9:.2f} nm and {skews['PI 30.0'] * 1e9:.2f} nm")


def preload(tmp):
    # References (PreloadReversal.mo: two identical drive trains, split 0.5, pinions on one rack):
    # - the preload keeps motor 1's torque positive and motor 2's negative through the speed
    #   reversals while |tau_ref| < preload / 0.5; without preload both change sign;
    # - the motors' differential mode (pinions locked together by the rack) is decoupled:
    #   J_m d'' + (d + K_balance) d' + c d = 2 preload for d = twist2 - twist1, a step from rest:
    #   it settles at 2 preload / c, overshooting by exp(-pi zeta / sqrt(1 - zeta^2)),
    #   zeta = (d + K_balance) / (2 sqrt(c J_m)).
    P, c, J_m, d = 40.0, 2e4, 5e-3, 2.0
    rows = simulated_rows(tmp, "PreloadReversal", source="PreloadReversal.mo", stop_time="2", interval="1e-4")
    peak_command = max(abs(r["tau_ref"]) for r in rows)
    if not peak_command < P / 0.5:
        sys.exit(f"the test needs |tau_ref| < 2 preload, got {peak_command}")
    if not (min(r["tau1"] for r in rows) > 0 and max(r["tau2"] for r in rows) < 0):
        sys.exit("with preload motor 1 must push forward and motor 2 backward all the time")
    if not abs(rows[-1]["twist2"] - rows[-1]["twist1"] - 2 * P / c) < 1e-6 * 2 * P / c:
        sys.exit(f"twist difference {rows[-1]['twist2'] - rows[-1]['twist1']!r}, reference 2 P / c = {2 * P / c!r}")
    unloaded = simulated_rows(tmp, "PreloadReversal", "-p", "preload=0", source="PreloadReversal.mo", stop_time="2", interval="1e-4")
    if not all(min(r[m] for r in unloaded) < 0 < max(r[m] for r in unloaded) for m in ("tau1", "tau2")):
        sys.exit("without preload both motors' torques must change sign at the reversals")
    for K_balance in (0.0, 8.0):
        run = simulated_rows(tmp, "PreloadReversal", "-p", f"K_balance={K_balance}", source="PreloadReversal.mo", stop_time="0.02",
                             interval="1e-5")
        zeta = (d + K_balance) / (2 * math.sqrt(c * J_m))
        overshoot = max(r["twist2"] - r["twist1"] for r in run) / (2 * P / c) - 1
        expected = math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
        if abs(overshoot - expected) > 0.01:
            sys.exit(f"K_balance = {K_balance}: overshoot {overshoot:.4f} of the preload twist, closed form {expected:.4f}")
        print(f"K_balance = {K_balance}: twist overshoot {overshoot:.4f}, closed form {expected:.4f}")
    print(f"preload {P} N.m: motor 1 in [{min(r['tau1'] for r in rows):.2f}, {max(r['tau1'] for r in rows):.2f}] N.m, "
          f"motor 2 in [{min(r['tau2'] for r in rows):.2f}, {max(r['tau2'] for r in rows):.2f}] N.m")


def rotary_axes(tmp):
    # Reference: axis interpolation (RotaryAxes.mo, rotary.nc): along G1 X50 A90 the angle A is
    # (pi/2) (x - 0.1)/0.05 at every instant, with the rates in the same ratio; G1 C45 ends at the
    # rotary origin 0.1 plus pi/4.
    rows = simulated_rows(tmp, "RotaryAxes", source="RotaryAxes.mo", stop_time="3", interval="0.001")
    for r in rows:
        if abs(r["a"] - math.pi / 2 * (r["x"] - 0.1) / 0.05) > 1e-9 or abs(r["wa"] - math.pi / 2 * r["vx"] / 0.05) > 1e-9:
            sys.exit(f"A does not follow X at t = {r['time']}: A {r['a']!r}, X {r['x']!r}")
    end = rows[-1]
    if abs(end["a"] - math.pi / 2) > 1e-9 or abs(end["c"] - (0.1 + math.pi / 4)) > 1e-9:
        sys.exit(f"end angles A {end['a']!r}, C {end['c']!r}")
    print(f"A follows X over {len(rows)} points; C ends at {end['c']:.9f} rad")


CASES = {"rotary_axes": rotary_axes, "circle_following": circle_following, "broken_program": broken_program, "gantry": gantry, "preload": preload}

if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        CASES[sys.argv[2]](tmp)
