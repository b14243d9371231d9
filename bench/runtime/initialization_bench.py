#!/usr/bin/env python3
"""Time of the initialization system of a vmtc-generated model: a chain of N hardening springs
(f = k (d + h d^3), h = 1 / L^2 a parameter of its own, so that no subexpression is shared
between rows and vmtc rolls the generated rows into loops) under a load F = k L / N on every
node, overdamped (c x_i' = f_(i+1) - f_i + F), starting in static equilibrium (initial equation
der(x[i]) = 0 for every node): 2N coupled nonlinear equations (x and x') solved by KINSOL from
x = 0. Each size is built once with vmtc and
run REPEAT times with the sparse analytic path (KLU and the generated initialization Jacobian)
and with the old dense difference-quotient path (--difference-jacobian), side by side; the dense
path is run up to --dense-max nodes only (its matrix is (2N)^2 doubles and its LU O(N^3)). Every
run is checked against the closed-form equilibrium: spring i carries (N - i + 1) F, its stretch d
is the real root of d + d^3 / L^2 = (N - i + 1) F / k (Cardano), x_N is the sum of the stretches
(|x_N - ref| is printed; a run off by more than 1e-4 relative stops the benchmark).
Prints medians of the initialization system's wall time (and the fastest run).
Usage: bench/runtime/initialization_bench.py [path/to/vmtc] [--repeat K] [--sizes N,N,...] [--dense-max N]
"""
import csv
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import benchlib  # noqa: E402

MODEL = """
model SpringChain
  parameter Integer n = {n};
  parameter Real k = 1e3 "stiffness [N/m]";
  parameter Real L = 0.01 "hardening length [m]";
  parameter Real h = 1 / L ^ 2 "hardening [1/m2]";
  parameter Real F = k * L / n "load on each node [N]";
  parameter Real c = 10 "damping [N.s/m]";
  Real x[n](each start = 0) "node displacements [m]";
  Real f[n] "spring forces [N]";
equation
  f[1] = k * (x[1] + h * x[1] ^ 3);
  for i in 2:n loop
    f[i] = k * ((x[i] - x[i - 1]) + h * (x[i] - x[i - 1]) ^ 3);
  end for;
  for i in 1:n - 1 loop
    c * der(x[i]) = f[i + 1] - f[i] + F;
  end for;
  c * der(x[n]) = F - f[n];
initial equation
  for i in 1:n loop
    der(x[i]) = 0;
  end for;
  annotation(experiment(StopTime = 1e-3, Interval = 1e-3));
end SpringChain;
"""


def stretch(load, k=1e3, L=0.01):
    # The real root of d^3 + L^2 d - L^2 load / k = 0 (Cardano; one real root since L^2 > 0).
    p, q = L * L, -L * L * load / k
    root = math.sqrt(q * q / 4 + p ** 3 / 27)
    return math.copysign(abs(-q / 2 + root) ** (1 / 3), -q / 2 + root) + math.copysign(abs(-q / 2 - root) ** (1 / 3), -q / 2 - root)


def end_displacement(n, k=1e3, L=0.01):
    load = k * L / n
    return sum(stretch((n - i + 1) * load) for i in range(1, n + 1))


def main():
    vmtc, repeat, _ = benchlib.arguments()
    args = sys.argv[1:]
    sizes = [int(s) for s in args[args.index("--sizes") + 1].split(",")] if "--sizes" in args else [1000, 2000, 5000, 10000, 20000]
    dense_max = int(args[args.index("--dense-max") + 1]) if "--dense-max" in args else 2000
    print(f"{'N':>6} {'unknowns':>9} {'path':>17} {'residuals':>10} {'init s':>9} {'(fastest)':>10} {'|x_N - ref|':>12}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            source = os.path.join(tmp, f"chain{n}.mo")
            with open(source, "w") as f:
                f.write(MODEL.replace("{n}", str(n)))
            executable = os.path.join(tmp, f"chain{n}")
            env = dict(os.environ, VMT_CACHE_DIR=os.path.join(tmp, "cache"))
            subprocess.run([vmtc, "build", source, "-m", "SpringChain", "-o", executable], check=True, env=env, capture_output=True)
            reference = end_displacement(n)
            for label, options in (("sparse analytic", []), ("dense difference", ["--difference-jacobian"])):
                if options and n > dense_max:
                    print(f"{n:>6} {2 * n:>9} {label:>17} {'skipped: above --dense-max':>33}")
                    continue
                seconds, residuals, error = [], 0, 0.0
                for _ in range(repeat):
                    result_file = os.path.join(tmp, "out.csv")
                    run = subprocess.run([executable, "-r", result_file, "--vars", f"time|x\\[{n}\\]", *options],
                                         capture_output=True, text=True, check=True)
                    if "warning" in run.stderr:
                        sys.exit(f"N = {n}, {label}: {run.stderr}")
                    seconds.append(float(re.search(r"initialization system .*, ([0-9.e+-]+) s", run.stdout).group(1)))
                    residuals = int(re.search(r"\(initialization (\d+)\)", run.stdout).group(1))
                    with open(result_file) as f:
                        first = list(csv.DictReader(f))[0]
                    error = abs(float(first[f"x[{n}]"]) - reference)
                    # Both stop on scaled residuals (docs/runtime.md); the chain's condition number grows like
                    # N^2, so the difference path, which stops just below the tolerance, is less accurate.
                    if error > 1e-4 * reference:
                        sys.exit(f"N = {n}, {label}: x_N = {first[f'x[{n}]']}, the closed form gives {reference}")
                print(f"{n:>6} {2 * n:>9} {label:>17} {residuals:>10} {statistics.median(seconds):>9.4g} {min(seconds):>10.4g} "
                      f"{error:>12.3g}")


if __name__ == "__main__":
    main()
