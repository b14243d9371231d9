#!/usr/bin/env python3
"""Flattening time and peak memory of vmtc for generated models of growing size.

Two families, each at about 10^3, 10^4 and 10^5 scalar equations:
  chain  - N mass-spring elements, each a component instance, connected by connect()
           (every element contributes 5 equations after flattening)
  array  - one model with Real arrays of size N and for-equations over them
Each size runs `vmtc flatten` REPEAT times; the median wall time and the peak resident memory
(getrusage of the child) are printed, with the growth ratio between consecutive sizes.
Usage: bench/frontend/flatten_bench.py [path/to/vmtc] [--repeat K] [--max N]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import benchlib  # noqa: E402

CHAIN = """
package Chain
  connector Flange
    Real s;
    flow Real f;
  end Flange;
  model Element
    parameter Real m = 1, c = 100;
    Flange a, b;
    Real s(start = 0), v(start = 0);
  equation
    a.s = s;
    der(s) = v;
    m * der(v) = a.f + b.f;
    b.f = c * (b.s - s);
  end Element;
  model Fixed
    Flange a;
  equation
    a.s = 0;
  end Fixed;
  model Model
    parameter Integer n = {n};
    Element e[n];
    Fixed ground;
  equation
    connect(ground.a, e[1].a);
    for i in 1:n - 1 loop
      connect(e[i].b, e[i + 1].a);
    end for;
  end Model;
end Chain;
"""

ARRAY = """
model ArrayModel
  parameter Integer n = {n};
  parameter Real k[n] = fill(2.0, n);
  Real x[n](each start = 1), y[n];
equation
  for i in 1:n loop
    der(x[i]) = -k[i] * x[i] + y[i];
  end for;
  y[1] = 0;
  for i in 2:n loop
    y[i] = x[i - 1];
  end for;
end ArrayModel;
"""


def run_once(vmtc, path, model):
    start = time.perf_counter()
    result = subprocess.run([vmtc, "flatten", path, "-m", model], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit(f"vmtc failed on {path}:\n{result.stderr[:2000]}")
    return elapsed


def main():
    vmtc, repeat, limit = benchlib.arguments()
    print(f"{'family':8} {'equations':>10} {'median s':>10} {'peak MiB':>9} {'time ratio':>11}")
    previous = {}
    with tempfile.TemporaryDirectory() as tmp:
        families = (("chain", CHAIN, "Chain.Model", 5), ("array", ARRAY, "ArrayModel", 2))
        for family, equations, path, model in benchlib.model_files(tmp, families, limit):
            times = [run_once(vmtc, path, model) for _ in range(repeat)]
            # ru_maxrss of RUSAGE_CHILDREN is the largest child so far: measure in a fresh process.
            measure = subprocess.run(["/usr/bin/env", "python3", "-c",
                "import resource,subprocess,sys;subprocess.run(sys.argv[1:],stdout=subprocess.DEVNULL);"
                "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)", vmtc, "flatten", path, "-m", model],
                capture_output=True, text=True)
            peak_mib = int(measure.stdout.strip()) / 1024
            median = statistics.median(times)
            ratio = f"{median / previous[family]:.1f}x" if family in previous else "-"
            previous[family] = median
            print(f"{family:8} {equations:>10} {median:>10.3f} {peak_mib:>9.1f} {ratio:>11}")


if __name__ == "__main__":
    main()
