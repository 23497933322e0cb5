#!/usr/bin/env python3
"""Plots of a collision run of ice-impact (doc/running.md), from
time_history.csv and design_curves.csv in the output folder:
  pressure_area.png      mean contact pressure vs contact area (nominal and
                         actual) on log-log axes with the design curves
  force_penetration.png  normal contact force vs penetration
  energies.png           the energy account vs time
and, for a run with 'Output/Structure response', what structure_response.py
writes (component energies, energy ratio, structure_response.csv).
Usage: plot_collision.py OUTPUT_DIRECTORY"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def save(fig, directory, name):
    target = os.path.join(directory, name)
    fig.tight_layout()
    fig.savefig(target + ".part.png", dpi=120)
    os.replace(target + ".part.png", target)
    plt.close(fig)


def main(directory):
    h = read(os.path.join(directory, "time_history.csv"))
    curves = []
    curve_file = os.path.join(directory, "design_curves.csv")
    if os.path.exists(curve_file):
        with open(curve_file, newline="") as f:
            curves = list(csv.DictReader(f))

    # Pressure-area: only rows with contact.
    fig, ax = plt.subplots(figsize=(6.5, 5))
    for area_key, pressure_key, label, style in (
            ("nominal_area", "nominal_pressure", "simulation, nominal area", "o-"),
            ("actual_area", "actual_pressure", "simulation, actual area", "s-")):
        pts = [(a, p / 1e6) for a, p in zip(h[area_key], h[pressure_key]) if a > 0 and p > 0]
        if pts:
            ax.plot([a for a, _ in pts], [p for _, p in pts], style, ms=2.5, lw=1, label=label)
    areas = [10 ** (e / 20.0) for e in range(-60, 41)]
    for c in curves:
        C, e = float(c["coefficient_MPa"]), float(c["exponent"])
        ax.plot(areas, [C * a ** e for a in areas], "--", lw=1.5,
                label=f'{c["name"]}: p = {C:g} A^{e:g}')
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("contact area A [m²]")
    ax.set_ylabel("mean pressure p [MPa]")
    ax.set_title("pressure-area")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, directory, "pressure_area.png")

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(h["penetration"], [f / 1e6 for f in h["normal_force"]], lw=1.2)
    ax.set_xlabel("penetration [m]")
    ax.set_ylabel("normal contact force [MN]")
    ax.set_title("force-penetration")
    ax.grid(alpha=0.3)
    save(fig, directory, "force_penetration.png")

    fig, ax = plt.subplots(figsize=(7.5, 5))
    t = [x * 1e3 for x in h["time"]]
    terms = [k for k in ("kinetic", "elastic", "plastic", "contact", "hourglass", "bulk_viscosity",
                         "damping", "eroded_kinetic", "eroded_internal") if k in h]
    for key in terms + ["external_work"]:
        ax.plot(t, [v / 1e3 for v in h[key]], lw=1.2, ls="--" if key == "external_work" else "-",
                label=key.replace("_", " "))
    total = [sum(h[k][i] for k in terms) for i in range(len(t))]
    ax.plot(t, [v / 1e3 for v in total], "k:", lw=1.5, label="sum of the terms")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("energy [kJ]")
    ax.set_title("energy balance")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    save(fig, directory, "energies.png")

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import structure_response
    structure_response.main(directory)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
