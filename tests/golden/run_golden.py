#!/usr/bin/env python3
"""Golden-file test runner for vmtc dumps and diagnostics.

Each test is one .mo file under tests/golden/<suite>/. Its first line says how to run vmtc:

    // vmtc: flatten -m Pkg.Model [-L lib]

and its end holds the expected output (stdout, then stderr, then the exit code) between

    // Result:
    // ...
    // endResult

(the OpenModelica testsuite convention). vmtc runs with tests/golden as the working directory, so
diagnostics name files as <suite>/<name>.mo. With --update the Result block is rewritten from the
actual output: review every changed line by hand before committing it.
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BEGIN, END = "// Result:", "// endResult"


def split(text):
    lines = text.splitlines()
    if BEGIN in lines:
        start = lines.index(BEGIN)
        stop = lines.index(END, start) if END in lines[start:] else len(lines)
        body = [l[3:] if l.startswith("// ") else l[2:] for l in lines[start + 1:stop]]
        return "\n".join(lines[:start]).rstrip("\n") + "\n", "\n".join(body)
    return text.rstrip("\n") + "\n", None


def run(vmtc, path):
    with open(path) as f:
        first = f.readline().strip()
    if not first.startswith("// vmtc:"):
        sys.exit(f"{path}: first line must be '// vmtc: <arguments>'")
    args = first[len("// vmtc:"):].split()
    relative = os.path.relpath(path, HERE)
    command = [vmtc] + args[:1] + [relative] + args[1:]
    result = subprocess.run(command, cwd=HERE, capture_output=True, text=True, timeout=60)
    output = result.stdout + result.stderr + f"exit: {result.returncode}"
    return output.rstrip("\n")


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: run_golden.py VMTC FILE... [--update]")
    update = "--update" in sys.argv
    vmtc = os.path.abspath(sys.argv[1])
    files = [f for f in sys.argv[2:] if f != "--update"]
    failed = 0
    for path in files:
        path = os.path.abspath(path)
        with open(path) as f:
            source, expected = split(f.read())
        actual = run(vmtc, path)
        if update:
            if actual != expected:
                block = "\n".join(("// " + l).rstrip() for l in actual.splitlines())
                with open(path, "w") as f:
                    f.write(source + "\n" + BEGIN + "\n" + block + "\n" + END + "\n")
                print(f"updated {os.path.relpath(path, HERE)}")
            continue
        if expected is None or actual != expected:
            failed += 1
            print(f"FAIL {os.path.relpath(path, HERE)}")
            import difflib
            for line in difflib.unified_diff((expected or "").splitlines(), actual.splitlines(), "expected", "actual", lineterm=""):
                print(line)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
