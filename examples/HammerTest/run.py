#!/usr/bin/env python3
"""The hammer test (VMT paper 5.1.1, Fig. 8) on the steel cantilever of tests/structure: its tip
FRF by linearization (vmtc frf) and by an impact in the time domain (a 0.2 ms half-sine pulse,
1 s of response, FFT of the deflection over FFT of the force, as a hammer test is evaluated),
plotted together as build/HammerTest-fig8.png; prints the first peak of each.
Usage: examples/HammerTest/run.py [path/to/vmtc]
"""
import csv
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "../..")


def main():
    vmtc = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build/bin/vmtc"))
    os.chdir(ROOT)
    os.makedirs("build/HammerTest", exist_ok=True)
    subprocess.run([sys.executable, "scripts/build-body", "tests/structure/Cantilever.geo", "--interface", "root", "--interface", "tip",
                    "--modes", "8", "-o", "build/HammerTest/body.vmtse"], check=True)
    model = os.path.join(HERE, "HammerTest.mo")
    subprocess.run([vmtc, "frf", model, "-m", "HammerTest.Linear", "--input", "F", "--output", "deflection", "--from", "50", "--to",
                    "5000", "--points", "400", "-r", "build/HammerTest/frf.csv"], check=True)
    with open("build/HammerTest/frf.csv") as f:
        linear = [[float(x) for x in row] for row in list(csv.reader(f))[1:]]
    subprocess.run([vmtc, "simulate", model, "-m", "HammerTest.Impact", "--stop-time", "1", "--interval", "5e-6", "--tolerance", "1e-8", "--max-step", "2e-5",
                    "--vars", "time|F|deflection", "-r", "build/HammerTest/impact.csv", "--quiet"], check=True)
    with open("build/HammerTest/impact.csv") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    t, force, u = data[:, names.index("time")], data[:, names.index("F")], data[:, names.index("deflection")]
    dt = t[1] - t[0]
    frequencies = np.fft.rfftfreq(len(t), dt)
    h = np.fft.rfft(u) / np.fft.rfft(force)
    band = (frequencies >= 50) & (frequencies <= 5000)
    f_impact = frequencies[band][np.argmax(np.abs(h[band]))]
    f_linear = max(linear, key=lambda r: r[1])[0]
    at100 = abs(h[np.argmin(np.abs(frequencies - 100))])
    linear100 = np.interp(100, [r[0] for r in linear], [r[1] for r in linear])
    print(f"hammer test: first peak {f_linear:.1f} Hz by linearization, {f_impact:.1f} Hz by the impact (1 Hz bins); "
          f"|H(100 Hz)| {linear100:.6g} and {at100:.6g} m/N")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    figure, axis = plt.subplots(figsize=(7, 4))
    axis.loglog([r[0] for r in linear], [r[1] for r in linear], label="linearization (vmtc frf)")
    axis.loglog(frequencies[band], np.abs(h[band]), "--", label="impact, FFT(u) / FFT(F)")
    axis.set_xlabel("frequency [Hz]")
    axis.set_ylabel("tip compliance [m/N]")
    axis.set_title("Hammer test at the tip of a flexible body (cf. VMT paper, Fig. 8)")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend()
    figure.tight_layout()
    figure.savefig("build/HammerTest-fig8.png", dpi=120)
    print("wrote build/HammerTest-fig8.png")


if __name__ == "__main__":
    main()
