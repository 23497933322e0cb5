#!/usr/bin/env python3
"""Pressure-area table of collision runs against a design curve.

For each run folder (with time_history.csv) prints one Markdown row: the
mean nominal pressure over A = A0 +- 10 % for A0 = 0.1, 0.25, 0.5, 1.0 m^2,
with its ratio to the design curve p = C A^e (default ISO 19906, 7.40
A^-0.70 MPa), the peak contact force, the eroded elements and the final
energy-balance error. Only the standard library is needed, except for
--plot FILE, which also draws these means (over log-spaced areas from 0.02
to 1.6 m^2, down to 0.5 MPa) of every run on log-log axes with the design curve, labelled
by folder name or by --labels a,b,c (matplotlib; re-run with Debian's
Python if this one has none).

    python3 scripts/pressure_area_table.py output/sensitivity/*
    python3 scripts/pressure_area_table.py --plot curves.png --labels "100 mm,50 mm" run1 run2
"""
import csv
import os
import sys

from matplotlib_python import ensure_matplotlib

AREAS = (0.1, 0.25, 0.5, 1.0)


def history(directory):
    with open(os.path.join(directory, "time_history.csv")) as f:
        return list(csv.DictReader(f))


def mean_pressure(data, area):
    """Mean nominal pressure [MPa] over A = area +- 10 %, None where never reached."""
    p = [float(r["nominal_pressure"]) for r in data
         if 0.9 * area <= float(r["nominal_area"]) <= 1.1 * area]
    return sum(p) / len(p) / 1e6 if p else None


def row(directory, coefficient, exponent):
    data = history(directory)
    cells = []
    for area in AREAS:
        mean = mean_pressure(data, area)
        if mean is None:
            cells.append("-")
            continue
        cells.append("%.2f (%.2f)" % (mean, mean / (coefficient * area ** exponent)))
    peak = max(float(r["normal_force"]) for r in data) / 1e6
    last = data[-1]
    return "| %s | %s | %.2f | %s | %.2f %% |" % (
        os.path.basename(os.path.normpath(directory)), " | ".join(cells), peak,
        last["eroded_elements"], 100 * float(last["energy_error"]))


def plot(target, directories, labels, coefficient, exponent):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    areas = [0.02 * (1.6 / 0.02) ** (k / 40) for k in range(41)]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for directory, label in zip(directories, labels):
        data = history(directory)
        points = [(a, mean_pressure(data, a)) for a in areas]
        points = [(a, p) for a, p in points if p is not None and p > 0]
        ax.loglog([a for a, _ in points], [p for _, p in points], label=label)
    ax.loglog(areas, [coefficient * a ** exponent for a in areas], "k--",
              label="ISO 19906 (%.2f A^%.2f)" % (coefficient, exponent))
    # Below 0.5 MPa the load path is lost; the curves leave the axes there.
    ax.set_ylim(bottom=0.5)
    ax.set_xlabel("nominal contact area [m$^2$]")
    ax.set_ylabel("nominal pressure, mean over A $\\pm$ 10 % [MPa]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(target + ".part.png", dpi=120)
    os.replace(target + ".part.png", target)


def main(arguments, coefficient=7.40, exponent=-0.70):
    target, labels = None, None
    while arguments and arguments[0] in ("--plot", "--labels"):
        if len(arguments) < 2:
            sys.exit(__doc__)
        if arguments[0] == "--plot":
            target = arguments[1]
        else:
            labels = arguments[1].split(",")
        arguments = arguments[2:]
    if not arguments:
        sys.exit(__doc__)
    if labels is not None and len(labels) != len(arguments):
        sys.exit("--labels: %d comma-separated labels for %d run folders" % (len(labels), len(arguments)))
    if target:
        ensure_matplotlib("--plot")
    print("| run | " + " | ".join("%g m^2" % a for a in AREAS) +
          " | peak force [MN] | eroded | energy error |")
    print("|---|" + "---:|" * (len(AREAS) + 3))
    for d in arguments:
        print(row(d, coefficient, exponent))
    if target:
        plot(target, arguments, labels or [os.path.basename(os.path.normpath(d)) for d in arguments],
             coefficient, exponent)


if __name__ == "__main__":
    main(sys.argv[1:])
