#!/usr/bin/env python3
"""Compile time (vmtc + C++ compiler, to a running executable) and generated source size.

  cascade  - 10^4 first-order systems in a cascade (10^4 equations)
  dense N  - M der(v) = -K q with dense N x N parameter matrices (N = 100, 500)
Each model is built once with an empty cache (vmtc build), timed end to end; the size of the
generated model.cpp is read from the cache. Prints seconds and MB side by side.
Usage: bench/codegen/compile_bench.py [path/to/vmtc] [--dense-max N]
"""
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import benchlib  # noqa: E402

DENSE = """
model Dense
  parameter Integer n = {n};
  parameter Real K[n, n] = {{if i == j then 2.0 else -1.0 / n for j in 1:n} for i in 1:n};
  Real q[n](each start = 0.01), v[n](each start = 0);
equation
  der(q) = v;
  der(v) = -K * q;
end Dense;
"""


def build(vmtc, source, model, tmp):
    path = os.path.join(tmp, model + ".mo")
    with open(path, "w") as f:
        f.write(source)
    cache = os.path.join(tmp, "cache-" + model)
    env = dict(os.environ, VMT_CACHE_DIR=cache)
    start = time.perf_counter()
    run = subprocess.run([vmtc, "build", path, "-m", model, "-o", os.path.join(tmp, model)], capture_output=True, text=True, env=env)
    seconds = time.perf_counter() - start
    if run.returncode != 0:
        return seconds, None, run.stderr.strip().splitlines()[-1] if run.stderr.strip() else "failed"
    size = sum(os.path.getsize(os.path.join(d, "model.cpp")) for d in (os.path.join(cache, x) for x in os.listdir(cache)))
    return seconds, size, ""


def main():
    args = sys.argv[1:]
    vmtc, _, _ = benchlib.arguments()
    dense_max = int(args[args.index("--dense-max") + 1]) if "--dense-max" in args else 500
    print(f"{'model':14} {'build s':>8} {'source MB':>10}  note")
    with tempfile.TemporaryDirectory() as tmp:
        cases = [("cascade 10^4", benchlib.CASCADE.replace("{n}", "10000"), "Cascade")]
        cases += [(f"dense {n}x{n}", DENSE.replace("{n}", str(n)), "Dense") for n in (100, 500) if n <= dense_max]
        for label, source, model in cases:
            seconds, size, note = build(vmtc, source, model, tmp)
            print(f"{label:14} {seconds:>8.1f} {size / 1e6 if size else float('nan'):>10.2f}  {note}")


if __name__ == "__main__":
    main()
