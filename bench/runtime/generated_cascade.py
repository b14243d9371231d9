#!/usr/bin/env python3
"""Cost per step of a vmtc-generated model: the cascade of N first-order systems of the published
OpenModelica figures (x_1' = -x_1 + 1, x_i' = -x_i + x_(i-1), x(0) = 0, t = 0..10, rtol 1e-6,
output every 0.01 s; OpenModelica: 0.32 ms/step at N = 6400, 1.22 ms/step at N = 25600, other
hardware). Each size is built once with vmtc and run REPEAT times with the analytic Jacobian and
with the difference Jacobian (--difference-jacobian), side by side; the result file keeps only
time, so the integration figure is the solver's. Prints medians (and the fastest run, the better
estimate on a shared machine).
Usage: bench/runtime/generated_cascade.py [path/to/vmtc] [--repeat K] [--sizes N,N,...]
"""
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


def statistics_of(text):
    steps = int(re.search(r"steps\s+(\d+)", text).group(1))
    integration = float(re.search(r"integration ([0-9.e+-]+)", text).group(1))
    jacobians = int(re.search(r"Jacobian evaluations\s+(\d+)", text).group(1))
    residuals = int(re.search(r"residual evaluations\s+(\d+)", text).group(1))
    return steps, integration, jacobians, residuals


def main():
    vmtc, repeat, _ = benchlib.arguments()
    args = sys.argv[1:]
    sizes = [int(s) for s in args[args.index("--sizes") + 1].split(",")] if "--sizes" in args else [6400, 25600]
    print(f"{'N':>7} {'jacobian':>10} {'steps':>6} {'residuals':>10} {'jacobians':>10} {'ms/step':>9} {'(fastest)':>10}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            source = os.path.join(tmp, f"cascade{n}.mo")
            with open(source, "w") as f:
                f.write(MODEL.replace("{n}", str(n)))
            executable = os.path.join(tmp, f"cascade{n}")
            env = dict(os.environ, VMT_CACHE_DIR=os.path.join(tmp, "cache"))
            subprocess.run([vmtc, "build", source, "-m", "GeneratedCascade", "-o", executable], check=True, env=env,
                           capture_output=True)
            for label, options in (("analytic", []), ("difference", ["--difference-jacobian"])):
                per_step, last = [], None
                for _ in range(repeat):
                    result = subprocess.run([executable, "-r", os.path.join(tmp, "out.csv"), "--vars", "time", *options],
                                            capture_output=True, text=True, check=True)
                    last = statistics_of(result.stdout)
                    per_step.append(last[1] / last[0])
                steps, _, jacobians, residuals = last
                print(f"{n:>7} {label:>10} {steps:>6} {residuals:>10} {jacobians:>10} "
                      f"{1e3 * statistics.median(per_step):>9.4f} {1e3 * min(per_step):>10.4f}")


if __name__ == "__main__":
    main()
