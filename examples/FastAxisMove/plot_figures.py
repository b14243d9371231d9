#!/usr/bin/env python3
"""Simulate examples/FastAxisMove and draw the VMT paper's figures 9 and 10 (section 5.1.2).

Fig. 9: axis position (setpoint and measured, red) and following (positioning) error (blue).
Fig. 10: axis velocity (blue) and motor force (red; both linear motors).

The model is simulated twice from the same compiled executable (vmtc caches it by content): as
written (full velocity and acceleration feedforward) and with both feedforward weights overridden
to 0 with -p (and once more with the velocity feedforward only). The peak following error of each
run and the peak motor forces are printed.

Usage: plot_figures.py VMTC [OUTDIR]   (OUTDIR defaults to build/; PNGs need matplotlib)
"""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "FastAxisMove.mo")
VARS = "time|positionSetpoint|positionActual|followingError|velocitySetpoint|velocityActual|motorForce1|motorForce2|motorForce"
NO_FEEDFORWARD = ["-p", "controller.velocityFeedforward=0", "-p", "controller.accelerationFeedforward=0"]
VELOCITY_FEEDFORWARD_ONLY = ["-p", "controller.accelerationFeedforward=0"]


def simulate(vmtc, result, *options):
    command = [vmtc, "simulate", MODEL, "-m", "FastAxisMove", "-r", result, "--quiet", "--vars", VARS, *options]
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")
    with open(result) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    columns = {n: [] for n in names}
    for r in rows[1:]:
        for n, x in zip(names, r):
            columns[n].append(float(x))
    return columns


def peak(values):
    return max(abs(x) for x in values)


def main():
    vmtc = os.path.abspath(sys.argv[1])
    outdir = sys.argv[2] if len(sys.argv) > 2 else "build"
    os.makedirs(outdir, exist_ok=True)
    ff = simulate(vmtc, os.path.join(outdir, "FastAxisMove.csv"))
    noff = simulate(vmtc, os.path.join(outdir, "FastAxisMove-no-feedforward.csv"), *NO_FEEDFORWARD)
    vff = simulate(vmtc, os.path.join(outdir, "FastAxisMove-velocity-feedforward.csv"), *VELOCITY_FEEDFORWARD_ONLY)
    print(f"peak following error with feedforward:          {peak(ff['followingError']) * 1e6:9.1f} um (paper: about 30 um)")
    print(f"peak following error with velocity feedforward: {peak(vff['followingError']) * 1e6:9.1f} um")
    print(f"peak following error without feedforward:       {peak(noff['followingError']) * 1e6:9.1f} um")
    for label, run in (("with feedforward", ff), ("without feedforward", noff)):
        print(f"peak motor force {label}: motor 1 {peak(run['motorForce1']):.0f} N, motor 2 {peak(run['motorForce2']):.0f} N, "
              f"total {peak(run['motorForce']):.0f} N")
    print(f"peak velocity {peak(ff['velocityActual']):.3f} m/s, final position {ff['positionActual'][-1] * 1e3:.4f} mm")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no figures written")
        return
    t = ff["time"]

    def figure(path, title, left_label, left_curves, right_label, right_curves, legend):
        """One figure in the paper's layout: two quantities over time on a left and a right axis.
        Curves are (values, colour, line style, label)."""
        fig, left = plt.subplots(figsize=(8, 4.5))
        right = left.twinx()
        for axis, curves in ((left, left_curves), (right, right_curves)):
            for values, colour, style, label in curves:
                axis.plot(t, values, color=colour, linestyle=style, label=label)
        left.set_xlabel("time [s]")
        left.set_ylabel(left_label, color=left_curves[0][1])
        right.set_ylabel(right_label, color=right_curves[0][1])
        lines = left.get_lines() + right.get_lines()
        left.legend(lines, [l.get_label() for l in lines], loc=legend)
        left.set_title(title)
        fig.tight_layout()
        fig.savefig(path, dpi=100)
        plt.close(fig)

    fig9 = os.path.join(outdir, "FastAxisMove-fig9.png")
    figure(fig9, "FastAxisMove, cf. VMT paper Fig. 9: axis position and positioning error",
           "axis position [mm]", [([x * 1e3 for x in ff["positionActual"]], "red", "-", "position (scale)"),
                                  ([x * 1e3 for x in ff["positionSetpoint"]], "darkred", ":", "position setpoint")],
           "following error [um]", [([x * 1e6 for x in ff["followingError"]], "blue", "-", "following error")],
           "lower right")
    fig10 = os.path.join(outdir, "FastAxisMove-fig10.png")
    figure(fig10, "FastAxisMove, cf. VMT paper Fig. 10: axis velocity and motor force",
           "axis velocity [m/min]", [([x * 60 for x in ff["velocityActual"]], "blue", "-", "velocity (table)"),
                                     ([x * 60 for x in ff["velocitySetpoint"]], "navy", ":", "velocity setpoint")],
           "motor force [N]", [(ff["motorForce1"], "red", "-", "force of motor 1"),
                               (ff["motorForce2"], "orange", "--", "force of motor 2")],
           "upper right")
    print(f"wrote {fig9} and {fig10}")


if __name__ == "__main__":
    main()
