#!/usr/bin/env python3
"""Time of `vmtc check` for a small model that uses one class of a large library.

A generated library of N classes (default 5000) in two layouts:
  directory - BigDir/package.mo, BigDir/package.order and one file per class
  file      - BigFile.mo, one package holding all classes
Each layout also holds one connector with a `stream` variable (outside the vmtc subset), which
must not keep the model from checking: such constructs are reported only for models that use them.
The model instantiates one class of the library; each layout runs REPEAT times and the median wall
time is printed (the goal is under 1 s).
Usage: bench/frontend/library_load_bench.py [path/to/vmtc] [--repeat K] [--classes N]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

CLASS = """model C{i:05d}
  parameter Real k = {k};
  Real x(start = 1);
equation
  der(x) = -k * x;
end C{i:05d};
"""

STREAM = """connector Fluid
  Real p;
  flow Real m_flow;
  stream Real h;
end Fluid;
"""

MODEL = """model Use
  {library}.C00042 c;
end Use;
"""


def write(path, text):
    with open(path, "w") as out:
        out.write(text)


def directory_library(root, classes):
    package = os.path.join(root, "BigDir")
    os.makedirs(package)
    write(os.path.join(package, "package.mo"), "package BigDir\nend BigDir;\n")
    names = [f"C{i:05d}" for i in range(classes)] + ["Fluid"]
    write(os.path.join(package, "package.order"), "\n".join(names) + "\n")
    for i in range(classes):
        write(os.path.join(package, f"C{i:05d}.mo"), "within BigDir;\n" + CLASS.format(i=i, k=1 + i % 7))
    write(os.path.join(package, "Fluid.mo"), "within BigDir;\n" + STREAM)


def file_library(root, classes):
    body = "".join(CLASS.format(i=i, k=1 + i % 7) for i in range(classes))
    write(os.path.join(root, "BigFile.mo"), "package BigFile\n" + body + STREAM + "end BigFile;\n")


def median_time(command, repeat):
    """(median seconds, exit code, first error line) of `command` run `repeat` times."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = subprocess.run(command, capture_output=True, text=True)
        times.append(time.perf_counter() - start)
    first_error = next((line for line in result.stderr.splitlines() if "error" in line), "")
    return statistics.median(times), result.returncode, first_error


def main():
    args = sys.argv[1:]
    here = os.path.dirname(os.path.abspath(sys.argv[0]))
    vmtc = args[0] if args and not args[0].startswith("--") else os.path.join(here, "../../build/bin/vmtc")
    repeat = int(args[args.index("--repeat") + 1]) if "--repeat" in args else 5
    classes = int(args[args.index("--classes") + 1]) if "--classes" in args else 5000
    with tempfile.TemporaryDirectory() as root:
        libraries = os.path.join(root, "lib")
        os.makedirs(libraries)
        directory_library(libraries, classes)
        file_library(libraries, classes)
        failed = False
        print(f"vmtc check of one model using 1 of {classes} library classes, median of {repeat} runs")
        for layout, library in (("directory", "BigDir"), ("file", "BigFile")):
            model = os.path.join(root, f"use_{library}.mo")
            write(model, MODEL.format(library=library))
            seconds, code, error = median_time([vmtc, "check", model, "-m", "Use", "-L", libraries], repeat)
            status = "ok" if code == 0 else f"FAILED (exit {code}): {error}"
            print(f"  {layout:9s} {seconds:7.3f} s  {status}")
            failed = failed or code != 0
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
