#!/usr/bin/env python3
"""Plot a material-point run of ice-impact: the yield surfaces in the
(p, sqrt(J2)) plane with the stress paths on them, and the axial
stress-strain curves.  Usage: plot_material_point.py OUTPUT_DIRECTORY"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def main(directory):
    surfaces = read_csv(os.path.join(directory, "yield_surfaces.csv"))
    with open(os.path.join(directory, "load_paths.csv"), newline="") as f:
        paths = list(csv.DictReader(f))

    temperatures = sorted({float(r["temperature"]) for r in paths}, reverse=True)
    colours = {t: plt.cm.coolwarm(1.0 - i / max(1, len(temperatures) - 1))
               for i, t in enumerate(temperatures)}
    styles = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1))]
    names = list(dict.fromkeys(r["load_path"] for r in paths))

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5))
    if surfaces:
        for t in temperatures:
            idx = [i for i, v in enumerate(surfaces["temperature"]) if v == t]
            p = [surfaces["p"][i] / 1e6 for i in idx]
            r = [surfaces["sqrtJ2"][i] / 1e6 for i in idx]
            ax1.plot(p, r, color=colours[t], lw=2.5, alpha=0.35,
                     label=f"yield surface {t:g} °C")
    # Paths of different temperatures often share a direction: draw the
    # warmer (smaller) ones on top and thicker so that both stay visible.
    for row in paths:
        data = read_csv(os.path.join(directory, row["file"]))
        t = float(row["temperature"])
        rank = temperatures.index(t)
        style = styles[names.index(row["load_path"]) % len(styles)]
        plot = dict(color=colours[t], ls=style, lw=1.2 + 1.2 * (rank == 0),
                    zorder=3 + len(temperatures) - rank,
                    label=f'{row["load_path"]}, {t:g} °C')
        ax1.plot([v / 1e6 for v in data["p"]],
                 [max(v, 0.0) ** 0.5 / 1e6 for v in data["J2"]], **plot)
        ax2.plot([-v * 100 for v in data["eps_xx"]],
                 [-v / 1e6 for v in data["sigma_xx"]], **plot)
    ax1.set_xlabel("pressure p [MPa] (compression positive)")
    ax1.set_ylabel(r"$\sqrt{J_2}$ [MPa]")
    ax1.set_title("Tsai-Wu yield surfaces and stress paths")
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.set_xlabel(r"axial strain $-\varepsilon_{xx}$ [%]")
    ax2.set_ylabel(r"axial stress $-\sigma_{xx}$ [MPa]")
    ax2.set_title("axial response")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    target = os.path.join(directory, "material_point.png")
    fig.savefig(target + ".part.png", dpi=120)
    os.replace(target + ".part.png", target)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
