#!/usr/bin/env python3
"""Parameter sweeps in one process against one process per run: RUNS short runs of the flagship
FastAxisMove (examples/, 0.4 s of simulated time each, CSV results of a few variables), the
feed acceleration A and jerk J varied from row to row. Side by side in one invocation, each
timed REPEAT times (alternating, so machine load hits all alike), medians of the wall time:
  separate  one model executable per row (the executable built once, as vmtc's cache does),
  sweep -j1 one `--sweep table.csv --jobs 1` run (same work, no process start-ups),
  sweep -jN the same on N threads (--jobs, default: the cores).
Every sweep's result files are checked byte for byte against the separate runs' first.
Usage: bench/runtime/sweep_bench.py [path/to/vmtc] [--repeat K] [--runs N] [--jobs N]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    args = sys.argv[1:]
    vmtc = args[0] if args and not args[0].startswith("--") else os.path.join(HERE, "../../build/bin/vmtc")
    repeat = int(args[args.index("--repeat") + 1]) if "--repeat" in args else 3
    runs = int(args[args.index("--runs") + 1]) if "--runs" in args else 100
    jobs = int(args[args.index("--jobs") + 1]) if "--jobs" in args else os.cpu_count()
    model = os.path.join(HERE, "../../examples/FastAxisMove/FastAxisMove.mo")
    with tempfile.TemporaryDirectory() as tmp:
        exe = os.path.join(tmp, "FastAxisMove")
        subprocess.run([vmtc, "build", model, "-m", "FastAxisMove", "-o", exe], check=True, capture_output=True)
        rows = [(5 + 10 * k / runs, 100 + 200 * k / runs) for k in range(runs)]
        table = os.path.join(tmp, "table.csv")
        with open(table, "w") as f:
            f.write("A,J\n" + "".join(f"{a!r},{j!r}\n" for a, j in rows))
        common = ["--quiet", "--vars", "time|positionActual|followingError"]

        def separate():
            for k, (a, j) in enumerate(rows, 1):
                subprocess.run([exe, *common, "-p", f"A={a!r}", "-p", f"J={j!r}", "-r", os.path.join(tmp, f"separate_{k}.csv")], check=True)

        def sweep(threads):
            def run():
                subprocess.run([exe, *common, "--sweep", table, "--jobs", str(threads), "-r", os.path.join(tmp, f"sweep{threads}.csv")],
                               check=True)
            return run

        variants = [("separate processes", separate), ("sweep --jobs 1", sweep(1)), (f"sweep --jobs {jobs}", sweep(jobs))]
        times = {name: [] for name, _ in variants}
        for _ in range(repeat):
            for name, run in variants:
                start = time.perf_counter()
                run()
                times[name].append(time.perf_counter() - start)
        width = len(str(runs))
        for threads in (1, jobs):
            for k in range(1, runs + 1):
                with open(os.path.join(tmp, f"separate_{k}.csv"), "rb") as f, \
                        open(os.path.join(tmp, f"sweep{threads}_{k:0{width}d}.csv"), "rb") as g:
                    if f.read() != g.read():
                        sys.exit(f"run {k} of the sweep on {threads} threads differs from its separate run")
    base = statistics.median(times["separate processes"])
    print(f"FastAxisMove, {runs} runs of 0.4 s, median of {repeat} (results identical byte for byte):")
    print(f"{'variant':>22} {'wall [s]':>10} {'fastest':>10} {'per run [ms]':>13} {'speed-up':>9}")
    for name, _ in variants:
        median = statistics.median(times[name])
        print(f"{name:>22} {median:10.3f} {min(times[name]):10.3f} {1000 * median / runs:13.2f} {base / median:9.2f}")


if __name__ == "__main__":
    main()
