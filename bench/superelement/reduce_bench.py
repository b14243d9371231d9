#!/usr/bin/env python3
"""Time of vmt-reduce on steel cantilevers of growing mesh size (the body of
tests/structure/Cantilever.geo scaled: L = 1 m, a = 0.08 m, n x m x m hexahedra, C3D8I, so about
3 (m+1)^2 (n+1) nodal DOFs plus CalculiX's 3 incompatible-mode nodes per element), two retained
faces, 20 fixed-interface modes. The body is meshed and assembled once per size (gmsh, CalculiX),
then vmt-reduce runs REPEAT times on the same matrices; prints the median and fastest wall time
and the first fixed-interface (clamped-clamped) frequency, for a sanity check: Euler-Bernoulli
gives 22.373 / (2 pi) sqrt(E I / (rho A L^4)) = 425.3 Hz, shear deformation (L / a = 12.5) a few
per cent less.
Usage: bench/superelement/reduce_bench.py [path/to/vmt-reduce] [--repeat K] [--sizes n:m,n:m,...]
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    args = sys.argv[1:]
    reduce = os.path.abspath(args[0] if args and not args[0].startswith("--") else os.path.join(HERE, "../../build/bin/vmt-reduce"))
    repeat = int(args[args.index("--repeat") + 1]) if "--repeat" in args else 3
    sizes = args[args.index("--sizes") + 1] if "--sizes" in args else "50:4,100:8,120:10"
    geo = open(os.path.join(HERE, "../../tests/structure/Cantilever.geo")).read()
    print(f"{'elements':>9} {'FE DOFs':>9} {'median [s]':>11} {'fastest [s]':>12} {'f1 [Hz]':>9}")
    for size in sizes.split(","):
        n, m = (int(x) for x in size.split(":"))
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "body.geo"), "w") as f:
                f.write(re.sub(r"L = .*?;\s*a = .*?;\s*n = .*?;\s*m = .*?;", f"L = 1.0; a = 0.08; n = {n}; m = {m};", geo, count=1))
            keep = os.path.join(tmp, "keep")
            subprocess.run([sys.executable, os.path.join(HERE, "../../scripts/build-body"), os.path.join(tmp, "body.geo"), "--interface", "root",
                            "--interface", "tip", "--modes", "20", "--keep", keep, "-o", os.path.join(tmp, "body.vmtse")],
                           check=True, capture_output=True, env=dict(os.environ, VMT_REDUCE=reduce, VMT_CACHE_DIR=tmp))
            times, line = [], ""
            for _ in range(repeat):
                start = time.perf_counter()
                line = subprocess.run([reduce, "--calculix", os.path.join(keep, "store"), "--mesh", os.path.join(keep, "mesh.inp"),
                                       "--interface", "root=ROOT", "--interface", "tip=TIP", "--modes", "20", "-o", os.path.join(tmp, "b.vmtse")],
                                      check=True, capture_output=True, text=True).stdout
                times.append(time.perf_counter() - start)
            dofs = int(re.search(r"(\d+) FE DOFs", line).group(1))
            first = float(re.search(r"modes \(([\d.e+]+)", line).group(1))
            print(f"{n * m * m:9d} {dofs:9d} {statistics.median(times):11.2f} {min(times):12.2f} {first:9.1f}")


if __name__ == "__main__":
    main()
