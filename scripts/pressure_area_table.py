#!/usr/bin/env python3
"""Pressure-area table of collision runs against a design curve.

For each run folder (with time_history.csv) prints one Markdown row: the
mean nominal pressure over A = A0 +- 10 % for A0 = 0.1, 0.25, 0.5, 1.0 m^2,
with its ratio to the design curve p = C A^e (default ISO 19906, 7.40
A^-0.70 MPa), the peak contact force, the eroded elements and the final
energy-balance error. Only the standard library is needed.

    python3 scripts/pressure_area_table.py output/sensitivity/*
"""
import csv
import os
import sys

AREAS = (0.1, 0.25, 0.5, 1.0)


def row(directory, coefficient, exponent):
    with open(os.path.join(directory, "time_history.csv")) as f:
        data = list(csv.DictReader(f))
    cells = []
    for area in AREAS:
        p = [float(r["nominal_pressure"]) for r in data
             if 0.9 * area <= float(r["nominal_area"]) <= 1.1 * area]
        if not p:
            cells.append("-")
            continue
        mean = sum(p) / len(p) / 1e6
        cells.append("%.2f (%.2f)" % (mean, mean / (coefficient * area ** exponent)))
    peak = max(float(r["normal_force"]) for r in data) / 1e6
    last = data[-1]
    return "| %s | %s | %.2f | %s | %.2f %% |" % (
        os.path.basename(os.path.normpath(directory)), " | ".join(cells), peak,
        last["eroded_elements"], 100 * float(last["energy_error"]))


def main(directories, coefficient=7.40, exponent=-0.70):
    print("| run | " + " | ".join("%g m^2" % a for a in AREAS) +
          " | peak force [MN] | eroded | energy error |")
    print("|---|" + "---:|" * (len(AREAS) + 3))
    for d in directories:
        print(row(d, coefficient, exponent))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
