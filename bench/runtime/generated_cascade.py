#!/usr/bin/env python3
"""Cost per step of a vmtc-generated model: the cascade of N first-order systems of the published
OpenModelica figures (x_1' = -x_1 + 1, x_i' = -x_i + x_(i-1), x(0) = 0, t = 0..10, rtol 1e-6,
output every 0.01 s; OpenModelica: 0.32 ms/step at N = 6400, 1.22 ms/step at N = 25600, other
hardware). Each size is built once with vmtc and run REPEAT times with the analytic Jacobian and
with the difference Jacobian (--difference-jacobian), side by side; the timed runs write only
time, so the integration figure is the solver's. With --baseline OTHER_VMTC (e.g. the main
branch's build) the same model is also built by that vmtc and its runs alternate with these, so
both see the same machine load. Every executable is checked once against the closed form
x_i(t) = 1 - exp(-t) sum_(k<i) t^k/k! at every output point (stages 1, 2, 5, 10, 20, 40; absolute
error at most 5e-4: the largest error of the main branch at N = 25600 is 1.4e-4, since IDA's error
test takes the RMS over all N unknowns, most of them at rest). Prints medians (and the fastest
run, the better estimate on a shared machine) of ms/step (IDASolve wall time over steps) and of
the output time (interpolation of the 1001 points included).
Usage: bench/runtime/generated_cascade.py [path/to/vmtc] [--repeat K] [--sizes N,N,...]
                                          [--baseline path/to/other/vmtc]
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
model GeneratedCascade
  parameter Integer n = {n};
  Real x[n](each start = 0, each fixed = true);
equation
  der(x[1]) = -x[1] + 1;
  for i in 2:n loop
    der(x[i]) = -x[i] + x[i - 1];
  end for;
  annotation(experiment(StopTime = 10, Interval = 0.01, Tolerance = 1e-6));
end GeneratedCascade;
"""

CHECKED_STAGES = (1, 2, 5, 10, 20, 40)
TOLERANCE = 5e-4


def statistics_of(text):
    steps = int(re.search(r"steps\s+(\d+)", text).group(1))
    integration = float(re.search(r"integration ([0-9.e+-]+)", text).group(1))
    output = float(re.search(r"output ([0-9.e+-]+)\)", text).group(1))
    jacobians = int(re.search(r"Jacobian evaluations\s+(\d+)", text).group(1))
    residuals = int(re.search(r"residual evaluations\s+(\d+)", text).group(1))
    return steps, integration, output, jacobians, residuals


def closed_form(i, t):
    """x_i(t) of the cascade from rest with a unit input: 1 - exp(-t) sum_(k<i) t^k / k!."""
    term, total = 1.0, 0.0
    for k in range(i):
        total += term
        term *= t / (k + 1)
    return 1.0 - math.exp(-t) * total


def largest_error(executable, tmp, options):
    """Runs once writing the checked stages; exits if any point is off by more than TOLERANCE."""
    result = os.path.join(tmp, "check.csv")
    names = "|".join(rf"x\[{i}\]" for i in CHECKED_STAGES)
    subprocess.run([executable, "-r", result, "--vars", names, *options], capture_output=True, check=True)
    worst = 0.0
    with open(result) as f:
        for row in csv.DictReader(f):
            t = float(row["time"])
            for i in CHECKED_STAGES:
                worst = max(worst, abs(float(row[f"x[{i}]"]) - closed_form(i, t)))
    if not worst <= TOLERANCE:
        sys.exit(f"{executable} {' '.join(options)}: error {worst:.3g} against the closed form exceeds {TOLERANCE}")
    return worst


def main():
    vmtc, repeat, _ = benchlib.arguments()
    args = sys.argv[1:]
    sizes = [int(s) for s in args[args.index("--sizes") + 1].split(",")] if "--sizes" in args else [6400, 25600]
    builds = [("this", vmtc)]
    if "--baseline" in args:
        builds.append(("baseline", args[args.index("--baseline") + 1]))
    # ratio: the median ms/step over that of this build with the same Jacobian.
    print(f"{'N':>7} {'build':>9} {'jacobian':>10} {'steps':>6} {'residuals':>10} {'jacobians':>10} {'ms/step':>9} "
          f"{'(fastest)':>10} {'ratio':>6} {'output s':>9} {'max error':>10}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            source = os.path.join(tmp, f"cascade{n}.mo")
            with open(source, "w") as f:
                f.write(MODEL.replace("{n}", str(n)))
            env = dict(os.environ, VMT_CACHE_DIR=os.path.join(tmp, "cache"))
            variants = []
            for label, compiler in builds:
                executable = os.path.join(tmp, f"cascade{n}-{label}")
                subprocess.run([compiler, "build", source, "-m", "GeneratedCascade", "-o", executable], check=True,
                               env=env, capture_output=True)
                for jacobian, options in (("analytic", []), ("difference", ["--difference-jacobian"])):
                    variants.append((label, jacobian, executable, options, largest_error(executable, tmp, options)))
            runs = {v[:2]: [] for v in variants}
            for _ in range(repeat):  # the variants alternate, so that each sees the same load
                for label, jacobian, executable, options, _ in variants:
                    result = subprocess.run([executable, "-r", os.path.join(tmp, "out.csv"), "--vars", "time", *options],
                                            capture_output=True, text=True, check=True)
                    runs[(label, jacobian)].append(statistics_of(result.stdout))
            for label, jacobian, _, _, error in variants:
                measured = runs[(label, jacobian)]
                per_step = [integration / steps for steps, integration, *_ in measured]
                reference = [integration / steps for steps, integration, *_ in runs[("this", jacobian)]]
                steps, _, _, jacobians, residuals = measured[-1]
                print(f"{n:>7} {label:>9} {jacobian:>10} {steps:>6} {residuals:>10} {jacobians:>10} "
                      f"{1e3 * statistics.median(per_step):>9.4f} {1e3 * min(per_step):>10.4f} "
                      f"{statistics.median(per_step) / statistics.median(reference):>6.2f} "
                      f"{statistics.median(m[2] for m in measured):>9.3f} {error:>10.2e}")


if __name__ == "__main__":
    main()
