#!/usr/bin/env python3
"""What a run with 'Output/Structure response' reports of the struck hull
(paper §3.2-3.3, Figs. 7-11, Table 3; doc/validation_fpso.md), from
time_history.csv in the output folder:
  structure_response.csv   one row: outer plating penetrated (time, depth),
                           peak hull deformation, final energy ratio, the
                           component shares at 0.5 m and 1 m penetration
  component_energies.png   internal energy (held + eroded) of each hull
                           component and of the ice vs penetration depth
  energy_ratio.png         ice internal / all internal vs hull deformation
                           (Fig. 7) and vs penetration depth (Figs. 8, 11)
Usage: structure_response.py OUTPUT_DIRECTORY"""
import csv
import os
import sys

SHARE_DEPTHS = (0.5, 1.0)  # paper Table 3


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def components(h, body):
    """Names of the body's parts, from the 'internal:<part>' columns."""
    return [k.split(":", 1)[1] for k in h if k.startswith("internal:" + body)]


def held_and_eroded(h, part):
    return [a + b for a, b in zip(h["internal:" + part], h["eroded:" + part])]


def interpolate(xs, ys, x):
    """ys at x on the rising curve xs (None beyond its end)."""
    for i in range(1, len(xs)):
        if xs[i] >= x >= xs[i - 1]:
            w = 0 if xs[i] == xs[i - 1] else (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + w * (ys[i] - ys[i - 1])
    return None


def summarise(h, hull="hull"):
    """The run's figures: a dict of column -> value."""
    parts = components(h, hull + "/")
    depth = h["penetration_depth"]
    energy = {p: held_and_eroded(h, p) for p in parts}
    row = {"peak_hull_deformation_m": max(h["hull_deformation"]),
           "final_penetration_depth_m": depth[-1],
           "final_ice_internal_ratio": h["ice_internal_ratio"][-1]}
    outer = [p for p in parts if p.endswith("outer_plating")]
    first = None
    if outer:
        first = next((i for i, e in enumerate(h["eroded:" + outer[0]]) if e > 0), None)
    row["outer_plating_penetrated"] = "yes" if first is not None else "no"
    row["penetrated_at_time_s"] = h["time"][first] if first is not None else ""
    row["penetrated_at_depth_m"] = depth[first] if first is not None else ""
    for d in SHARE_DEPTHS:
        values = {p: interpolate(depth, energy[p], d) for p in parts}
        total = sum(v for v in values.values() if v is not None)
        for p in parts:
            name = p.split("/", 1)[1]
            v = values[p]
            row[f"share_{name}_at_{d:g}m_percent"] = (100 * v / total
                                                      if v is not None and total > 0 else "")
    return row


def plot(h, directory, hull="hull", ice="iceberg"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def save(fig, name):
        target = os.path.join(directory, name)
        fig.tight_layout()
        fig.savefig(target + ".part.png", dpi=120)
        os.replace(target + ".part.png", target)
        plt.close(fig)

    depth = h["penetration_depth"]
    fig, ax = plt.subplots(figsize=(7, 4.8))
    for p in components(h, hull + "/") + components(h, ice):
        ax.plot(depth, [e / 1e6 for e in held_and_eroded(h, p)], lw=1.3, label=p.replace("_", " "))
    ax.set_xlabel("penetration depth [m]")
    ax.set_ylabel("internal energy, held + eroded [MJ]")
    ax.set_title("energy of each component")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, "component_energies.png")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    axes[0].plot(h["hull_deformation"], h["ice_internal_ratio"], lw=1.3)
    axes[0].set_xlabel("hull deformation [m]")
    axes[1].plot(depth, h["ice_internal_ratio"], lw=1.3)
    axes[1].set_xlabel("penetration depth [m]")
    axes[0].set_ylabel("ice internal / all internal")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.set_ylim(0, 1)
    save(fig, "energy_ratio.png")


def bodies(directory):
    """The 'Structure' and 'Striking body' of the run's parameters.prm
    (hull, iceberg where it does not name them)."""
    names = {"Structure": "hull", "Striking body": "iceberg"}
    section = []
    try:
        with open(os.path.join(directory, "parameters.prm")) as f:
            for line in f:
                words = line.split("#", 1)[0].split()
                if words[:1] == ["subsection"]:
                    section.append(" ".join(words[1:]))
                elif words[:1] == ["end"] and section:
                    section.pop()
                elif words[:1] == ["set"] and section[-1:] == ["Structure response"] and "=" in words:
                    key = " ".join(words[1:words.index("=")])
                    if key in names and words.index("=") + 1 < len(words):
                        names[key] = " ".join(words[words.index("=") + 1:])
    except OSError:
        pass
    return names["Structure"], names["Striking body"]


def main(directory):
    h = read(os.path.join(directory, "time_history.csv"))
    if "penetration_depth" not in h:
        return False
    hull, ice = bodies(directory)
    row = summarise(h, hull)
    target = os.path.join(directory, "structure_response.csv")
    with open(target + ".part", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(row))
        writer.writeheader()
        writer.writerow(row)
    os.replace(target + ".part", target)
    plot(h, directory, hull, ice)
    return True


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
