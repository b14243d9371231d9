#!/usr/bin/env python3
"""The CNC interpolator (VMT.CNC.ProgramInterpolator) in simulated models. Usage:
    run_cnc.py VMTC CASE      (CASE: one of CASES at the end)
References: the closed-form radius reduction of a circle followed by first-order (P) position
loops, r (1 - 1/sqrt(1 + (v/(R Kv))^2)) (the gain of 1/(1 + s/Kv) at w = v/r), and the error
messages of a broken program. The setpoint's own radius (the interpolator's filters shrink it)
is checked against the filters' transfer function in FeedPlannerTest.cpp."""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VMTC = sys.argv[1]
R, FEED, KV = 0.02, 0.05, 20.0  # tests/cnc/circle.nc: R = 20 mm at F3000; CircleFollowing.Kv


def simulate(tmp, name, *options):
    """vmtc simulate in tmp (the programs are found relative to the run's directory)."""
    for program in ("circle.nc", "broken.nc"):
        shutil.copy(os.path.join(HERE, program), tmp)
    result = os.path.join(tmp, name + ".csv")
    run = subprocess.run([VMTC, "simulate", os.path.join(HERE, "CircleFollowing.mo"), "-m", name, "--stop-time", "9",
                          "--interval", "0.002", "--tolerance", "1e-9", "-r", result, *options],
                         capture_output=True, text=True, timeout=600, cwd=tmp)
    return run, result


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


CASES = {"circle_following": circle_following, "broken_program": broken_program}

if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        CASES[sys.argv[2]](tmp)
