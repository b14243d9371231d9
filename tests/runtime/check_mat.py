#!/usr/bin/env python3
"""Reads libvmtrt's MAT v4 results with scipy.io.loadmat, independently of MatWriter.

Checks the Dymola/OpenModelica layout (Aclass, name, description, dataInfo, data_1, data_2 as in
OpenModelica's simulation_result_mat4.cpp): every name, the alias and negated alias rows, the
parameters in data_1, the values against the closed form x = x0 exp(-a t), a file left unclosed
by a crash, and a run stopped by SIGINT.

Usage: check_mat.py LINEAR_DECAY_MODEL MAT_TRUNCATION_FIXTURE WORK_DIR
"""
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import scipy.io


def strings(matrix):
    """A MAT v4 text matrix stored one string per column (binTrans), as Python strings."""
    return ["".join(column).rstrip("\0").rstrip() for column in np.asarray(matrix).T]


def load(path):
    mat = scipy.io.loadmat(path, chars_as_strings=False)
    aclass = ["".join(row).rstrip("\0").rstrip() for row in mat["Aclass"]]
    assert aclass == ["Atrajectory", "1.1", "", "binTrans"], aclass
    names, descriptions = strings(mat["name"]), strings(mat["description"])
    info = np.asarray(mat["dataInfo"])
    assert info.shape == (4, len(names)), info.shape
    return mat, names, descriptions, info


def signal_values(mat, names, info, name):
    """The values of `name` as a reader resolves them: matrix, signed row (negative: negated)."""
    column = names.index(name)
    matrix, row = int(info[0, column]), int(info[1, column])
    data = mat["data_2"] if matrix in (0, 2) else mat["data_1"]
    values = data[abs(row) - 1, :]
    return -values if row < 0 else values


def check_full_run(model, work):
    path = os.path.join(work, "full.mat")
    done = subprocess.run([model, "-r", path, "-p", "a=1.5", "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    mat, names, descriptions, info = load(path)
    assert names == ["time", "x", "y", "der(x)", "sub.x", "minusY", "a", "x0", "tau"], names
    assert descriptions[1] == "the state [m]" and descriptions[6] == "decay rate [1/s]", descriptions
    # time and the variables in data_2, the parameters in data_1 (rows after time).
    assert list(info[0]) == [0, 2, 2, 2, 2, 2, 1, 1, 1], info
    assert info[1, 4] == info[1, 1], "sub.x must share the row of x"
    assert info[1, 5] == -info[1, 2], "minusY must be the negated row of y"
    data1 = mat["data_1"]
    assert data1.shape == (4, 2), data1.shape
    assert list(data1[0]) == [0.0, 1.0], data1[0]
    for name, value in (("a", 1.5), ("x0", 1.0), ("tau", 1 / 1.5)):
        assert np.allclose(signal_values(mat, names, info, name), value, rtol=1e-15), name
    t = signal_values(mat, names, info, "time")
    assert len(t) == 101 and t[0] == 0 and t[-1] == 1, t
    x = np.exp(-1.5 * t)
    assert np.allclose(signal_values(mat, names, info, "x"), x, rtol=0, atol=1e-6)
    assert np.allclose(signal_values(mat, names, info, "y"), 2 * x, rtol=0, atol=1e-6)
    assert np.allclose(signal_values(mat, names, info, "der(x)"), -1.5 * x, rtol=0, atol=1e-4)
    assert np.array_equal(signal_values(mat, names, info, "sub.x"), signal_values(mat, names, info, "x"))
    assert np.array_equal(signal_values(mat, names, info, "minusY"), -signal_values(mat, names, info, "y"))


def check_truncated_file(fixture, work):
    path = os.path.join(work, "truncated.mat")
    subprocess.run([fixture, path], check=True)
    mat, names, _, info = load(path)
    t = signal_values(mat, names, info, "time")
    assert np.allclose(t, 0.1 * np.arange(10)), t
    assert np.allclose(signal_values(mat, names, info, "x"), np.exp(-2 * t), rtol=1e-15)


def check_interrupted_run(model, work):
    path = os.path.join(work, "interrupted.mat")
    process = subprocess.Popen([model, "-r", path, "--stop-time", "1e9", "--interval", "0.1", "--max-step", "1e-3",
                                "--quiet"],
                               stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=30)
    assert process.returncode == 1, (process.returncode, err)
    assert "LinearDecay: error: interrupted at t = " in err, err
    mat, names, _, info = load(path)
    t = signal_values(mat, names, info, "time")
    assert len(t) > 1 and np.all(np.diff(t) > 0), t
    assert np.allclose(signal_values(mat, names, info, "x"), np.exp(-2 * t), rtol=0, atol=1e-6)


def main():
    model, fixture, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    check_full_run(model, work)
    check_truncated_file(fixture, work)
    check_interrupted_run(model, work)
    print("check_mat.py: all MAT checks passed")


if __name__ == "__main__":
    main()
