#!/usr/bin/env python3
"""Convergence study of a rigid-plate run (doc/validation_sphere_rigid_plate.md,
"Convergence"): the scenario run with the time step, the bulk viscosity and
the plate speed changed one at a time, and the nominal pressure at 0.1,
0.25, 0.5 and 1.0 m^2 of every run with the spread (max - min) / mean of
each group. A result that moves more than its spread decides nothing.

    python3 scripts/convergence_study.py [--prm prm/sphere_rigid_plate_quick.prm]
        [--tensile-failure "erode (crack speed)"] [--ranks 2] [--output output/convergence]
        [--groups step,viscosity,speed] [--mesh 0.1,0.07,0.05]
        [--set "Element/Hourglass control=assumed strain" ...] [--ensemble N]
        [--safety-factors 0.9,0.6,0.45] [--safety-factor 0.9]

Each run is the parameter file with entries appended (the last 'set' of an
entry wins in a deal.II parameter file): 'Time/Safety factor' 0.9 / 0.6 /
0.45; 'Element/Bulk viscosity' true / false; the plate speed 2 / 1 / 0.5 m/s
with the end time scaled to the same travel; and, with --mesh, the element
sizes given; --set adds entries (path=value) to every run, and sets the
base value of the safety factor or the bulk viscosity where a group does
not vary them. With --ensemble
N each run is repeated N times with its safety factor changed by k 1e-6
(k = 0 .. N-1), a perturbation far below any discretisation error: where
the runs of one ensemble differ as much as the group's runs, the spread is
the sensitivity of a bifurcation (which element fails first), not a
time-step error, and the ensemble's mean and standard deviation are what
can converge. Needs only the standard library and build/ice-impact.
"""
import argparse
import csv
import os
import subprocess
import sys
import time

AREAS = (0.1, 0.25, 0.5, 1.0)
ISO = (7.40, -0.70)  # ISO 19906 ALIE p = C A^e [MPa, m^2]


def override(entries):
    """Parameter-file text that sets each 'a/b/c' path to its value."""
    text = ""
    for path, value in entries.items():
        parts = path.split("/")
        for p in parts[:-1]:
            text += "subsection %s\n" % p
        text += "set %s = %s\n" % (parts[-1], value)
        text += "end\n" * (len(parts) - 1)
    return text


def pressures(folder):
    """Mean nominal pressure [MPa] over A0 +- 10 % for each A0 (None where never reached)."""
    with open(os.path.join(folder, "time_history.csv")) as f:
        data = list(csv.DictReader(f))
    result = []
    for area in AREAS:
        p = [float(r["nominal_pressure"]) for r in data
             if 0.9 * area <= float(r["nominal_area"]) <= 1.1 * area]
        result.append(sum(p) / len(p) / 1e6 if p else None)
    return result, float(data[-1]["energy_error"]), int(float(data[-1]["eroded_elements"]))


def run(args, name, entries):
    folder = os.path.join(args.output, name)
    settings = {"Output/Directory": folder, "Output/Overwrite existing output": "true",
                "Output/Plots": "false", "Output/VTU interval": "0",
                "Output/Time history interval": "10", "Checkpoint/Interval": "0"}
    if args.tensile_failure:
        settings["Bodies/iceberg/Material models/tsai-wu ice/Failure/Tensile failure"] = \
            args.tensile_failure
    for entry in args.set:
        path, value = entry.split("=", 1)
        settings[path.strip()] = value.strip()
    settings.update(entries)
    os.makedirs(args.output, exist_ok=True)
    prm = os.path.join(args.output, name + ".prm")
    with open(args.prm) as f:
        base = f.read()
    with open(prm, "w") as f:
        f.write(base + "\n# convergence_study.py\n" + override(settings))
    command = [args.executable, prm]
    if args.ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(args.ranks)] + command
    start = time.time()
    with open(os.path.join(args.output, name + ".log"), "w") as log:
        status = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT)
    seconds = time.time() - start
    if status != 0:
        print("%s: failed (see %s.log)" % (name, os.path.join(args.output, name)), file=sys.stderr)
        return None
    return pressures(folder) + (seconds,)


def spread(values):
    values = [v for v in values if v is not None]
    if len(values) < 2:
        return None
    mean = sum(values) / len(values)
    return (max(values) - min(values)) / mean if mean > 0 else None


def spread_cells(values_per_area):
    """Table cells: the spread of each area's values, relative and in units of the ISO value."""
    cells = []
    for area, values in zip(AREAS, values_per_area):
        values = [v for v in values if v is not None]
        relative = spread(values)
        cells.append("-" if relative is None else "%.0f %% (%.2f ISO)" % (
            100 * relative, (max(values) - min(values)) / (ISO[0] * area ** ISO[1])))
    return cells


def ensemble_study(args, groups):
    """Each run of each group as an ensemble of N perturbed runs: mean +- sd per area."""
    print("| group | run | " + " | ".join("%g m^2 [MPa]: mean +- sd (/ISO)" % a for a in AREAS) +
          " | runs | wall [s] |")
    print("|---|---|" + "---:|" * (len(AREAS) + 2))
    total = 0.0
    done = {}
    for group, runs in groups:
        means = []
        for label, entries in runs:
            key = tuple(sorted(entries.items()))
            if key not in done:
                members = []
                for k in range(args.ensemble):
                    perturbed = dict(entries)
                    perturbed["Time/Safety factor"] = "%.9f" % (
                        float(entries["Time/Safety factor"]) * (1 + 1e-6 * k))
                    result = run(args, "%s_%d" % (label.replace(" ", "_"), k), perturbed)
                    if result:
                        total += result[3]
                        members.append(result[0])
                done[key] = members
            members = done[key]
            cells, row_means = [], []
            for i, area in enumerate(AREAS):
                values = [m[i] if m[i] is not None else 0.0 for m in members]
                if not values:
                    cells.append("-")
                    row_means.append(None)
                    continue
                mean = sum(values) / len(values)
                sd = (sum((v - mean) ** 2 for v in values) / (len(values) - 1)) ** 0.5 \
                    if len(values) > 1 else 0.0
                iso = ISO[0] * area ** ISO[1]
                cells.append("%.2f +- %.2f (%.2f)" % (mean, sd, mean / iso))
                row_means.append(mean)
            means.append(row_means)
            print("| %s | %s | %s | %d | |" % (group, label, " | ".join(cells), len(members)))
        cells = spread_cells([m[i] for m in means] for i in range(len(AREAS)))
        print("| %s | **spread of the means** | %s | | |" % (group, " | ".join(cells)))
        sys.stdout.flush()
    print("\nmachine time of the runs: %.0f s" % total)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--prm", default=os.path.join(here, "..", "prm", "sphere_rigid_plate_quick.prm"))
    parser.add_argument("--executable", default=os.path.join(here, "..", "build", "ice-impact"))
    parser.add_argument("--tensile-failure", default="",
                        help="'Tensile failure' of the ice for every run (default: the file's)")
    parser.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                        help="an entry set in every run, e.g. 'Element/Hourglass control=assumed strain'")
    parser.add_argument("--safety-factor", type=float, default=0.9,
                        help="the safety factor of the base run (and of the other groups)")
    parser.add_argument("--safety-factors", default="0.9,0.6,0.45",
                        help="the safety factors of the time-step group")
    parser.add_argument("--ensemble", type=int, default=1,
                        help="repeat each run N times with the safety factor changed by k 1e-6")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--output", default="output/convergence")
    parser.add_argument("--groups", default="step,viscosity,speed")
    parser.add_argument("--mesh", default="", help="element sizes [m] of a mesh series, e.g. 0.1,0.07,0.05")
    parser.add_argument("--speed", type=float, default=2.0, help="the plate speed of the base run [m/s]")
    parser.add_argument("--end-time", type=float, default=0.15, help="the end time at the base speed [s]")
    args = parser.parse_args()

    # Every run sets the varied entries, the base values unless varied, so
    # that the base run is run once for all groups.
    base = {"Time/Safety factor": "%g" % args.safety_factor, "Element/Bulk viscosity": "true"}
    # A --set of a base entry sets the base value (the groups vary it still).
    for entry in args.set:
        path, value = entry.split("=", 1)
        if path.strip() in base:
            base[path.strip()] = value.strip()

    def varied(entries):
        result = dict(base)
        result.update(entries)
        return result

    def at_speed(v):
        return {"Contact/rigid plate/Velocity": "0, 0, %g" % v,
                "Time/End time": "%g" % (args.end_time * args.speed / v)}

    groups = []
    names = args.groups.split(",") if args.groups else []
    if "step" in names:
        groups.append(("time step", [("safety %g" % s, varied({"Time/Safety factor": "%g" % s}))
                                     for s in map(float, args.safety_factors.split(","))]))
    if "viscosity" in names:
        groups.append(("bulk viscosity", [("viscosity %s" % b, varied({"Element/Bulk viscosity": b}))
                                          for b in ("true", "false")]))
    if "speed" in names:
        groups.append(("plate speed", [("speed %g" % v, varied(at_speed(v) if v != args.speed else {}))
                                       for v in (2.0, 1.0, 0.5)]))
    if args.mesh:
        groups.append(("mesh", [("mesh %g" % h,
                                 varied({"Bodies/iceberg/Shapes/sphere/Element size": "%g" % h}))
                                for h in map(float, args.mesh.split(","))]))

    if args.ensemble > 1:
        ensemble_study(args, groups)
        return
    done = {}
    print("| group | run | " + " | ".join("%g m^2 [MPa] (/ISO)" % a for a in AREAS) +
          " | eroded | energy error | wall [s] |")
    print("|---|---|" + "---:|" * (len(AREAS) + 3))
    total = 0.0
    for group, runs in groups:
        results = []
        for label, entries in runs:
            key = tuple(sorted(entries.items()))
            if key not in done:
                done[key] = run(args, label.replace(" ", "_"), entries)
                if done[key]:
                    total += done[key][3]
            result = done[key]
            results.append(result)
            if result is None:
                print("| %s | %s | failed |" % (group, label))
                continue
            p, error, eroded, seconds = result
            cells = ["-" if x is None else "%.2f (%.2f)" % (x, x / (ISO[0] * a ** ISO[1]))
                     for x, a in zip(p, AREAS)]
            print("| %s | %s | %s | %d | %.2f %% | %.0f |" % (group, label, " | ".join(cells), eroded,
                                                               100 * error, seconds))
        cells = spread_cells([r[0][k] for r in results if r] for k in range(len(AREAS)))
        print("| %s | **spread** | %s | | | |" % (group, " | ".join(cells)))
        sys.stdout.flush()
    print("\nmachine time of the runs: %.0f s" % total)


if __name__ == "__main__":
    main()
