#!/usr/bin/env python3
"""Time of the structural passes (vmtc check --timings) for generated models of growing size.

  cascade - N first-order systems in a cascade, x[i]' = x[i-1] - x[i] (no index reduction)
  rigid   - a chain of N masses where every neighbour pair is coupled rigidly through a
            massless rod (s[i+1] = s[i] + 1), so index reduction is needed at every joint
Sizes are in scalar equations (10^3 .. 10^5, and 10^6 with --max 1000000). Prints the median over
REPEAT runs of each pass and of their sum, and the growth ratio of the sum between sizes.
Usage: bench/structure/structure_bench.py [path/to/vmtc] [--repeat K] [--max N]
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import benchlib  # noqa: E402

RIGID = """
model RigidChain
  parameter Integer n = {n};
  parameter Real m = 1, c = 10;
  Real s[n](each start = 0), v[n](each start = 0), f[n - 1];
equation
  // mass 1 on a spring to the ground, each further mass pulled by the rod force
  m * der(v[1]) = -c * s[1] + f[1];
  for i in 2:n - 1 loop
    m * der(v[i]) = f[i] - f[i - 1];
  end for;
  m * der(v[n]) = -f[n - 1];
  for i in 1:n loop
    der(s[i]) = v[i];
  end for;
  for i in 1:n - 1 loop
    s[i + 1] = s[i] + 1;
  end for;
end RigidChain;
"""


def timings(vmtc, path, model):
    result = subprocess.run([vmtc, "check", path, "-m", model, "--timings"], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"vmtc failed on {path}:\n{result.stdout[-2000:]}{result.stderr[-2000:]}")
    passes = dict((name, float(ms)) for name, ms in re.findall(r"^\s+(\w+)\s+([0-9.]+) ms$", result.stdout, re.M))
    return passes


def main():
    vmtc, repeat, limit = benchlib.arguments()
    print(f"{'model':8} {'equations':>10} {'lower ms':>9} {'alias ms':>9} {'index ms':>9} {'blt ms':>8} {'init ms':>8} "
          f"{'total ms':>9} {'ratio':>6}")
    previous = {}
    with tempfile.TemporaryDirectory() as tmp:
        families = (("cascade", benchlib.CASCADE, "Cascade", 1), ("rigid", RIGID, "RigidChain", 3))
        for family, equations, path, model in benchlib.model_files(tmp, families, limit):
            runs = [timings(vmtc, path, model) for _ in range(repeat)]
            median = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
            total = sum(median.values())
            ratio = f"{total / previous[family]:.1f}x" if family in previous else "-"
            previous[family] = total
            print(f"{family:8} {equations:>10} {median.get('lower', 0):>9.1f} {median.get('alias', 0):>9.1f} "
                  f"{median.get('index_reduce', 0):>9.1f} {median.get('blt', 0):>8.1f} {median.get('initialization', 0):>8.1f} "
                  f"{total:>9.1f} {ratio:>6}")


if __name__ == "__main__":
    main()
