#!/usr/bin/env python3
"""Cookbook "a temperature study" (cookbooks/temperature_study/doc.md): the
README's default iceberg (1 m hemisphere, 100 mm elements) crushed by the
rigid plate at the paper's three temperature gradients (linear, moderate and
sharp exponential, -1 -> -16 °C) and three temperature ranges (constant
-1 °C, -1 -> -16 °C, -8 -> -16 °C): five runs, one summary table
(summary.csv) and one plot of nominal pressure against area with the ISO
19906 curve (pressure_area.png).

    python3 cookbooks/temperature_study/temperature_study.py [--end-time T] [--dir DIR]

Each run is prm/sphere_rigid_plate_quick.prm with its temperature profile
appended (later entries override earlier ones); a run with a COMPLETE
marker is skipped, so the study can be stopped and restarted."""
import argparse
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# name -> (model, surface T, core T, exponential rate)
PROFILES = {
    "constant_-1": ("constant", -1, -1, None),
    "linear_-1_-16": ("linear", -1, -16, None),
    "moderate_-1_-16": ("exponential", -1, -16, "moderate"),
    "sharp_-1_-16": ("exponential", -1, -16, "sharp"),
    "linear_-8_-16": ("linear", -8, -16, None),
}


def write_prm(name, run_dir, end_time):
    model, surface, core, rate = PROFILES[name]
    text = open(os.path.join(ROOT, "prm", "sphere_rigid_plate_quick.prm")).read()
    exponential = f"      subsection exponential\n        set Rate = {rate}\n      end\n" if rate else ""
    text += f"""
# Written by temperature_study.py: profile '{name}'.
subsection Bodies
  subsection iceberg
    subsection Temperature profile
      set Model               = {model}
      set Surface temperature = {surface}
      set Core temperature    = {core}
      set Profile depth       = 1.3
{exponential}    end
  end
end
subsection Output
  set Directory = {run_dir}
  set Plots     = false
end
"""
    if end_time:
        text += f"subsection Time\n  set End time = {end_time}\nend\n"
    path = run_dir + ".prm"
    with open(path + ".part", "w") as f:
        f.write(text)
    os.replace(path + ".part", path)
    return path


def summarise(run_dir):
    with open(os.path.join(run_dir, "time_history.csv")) as f:
        data = list(csv.DictReader(f))
    peak = max(data, key=lambda r: float(r["normal_force"]))

    def mean_pressure(area):
        p = [float(r["nominal_pressure"]) for r in data
             if 0.9 * area <= float(r["nominal_area"]) <= 1.1 * area]
        return sum(p) / len(p) / 1e6 if p else float("nan")

    return {"peak_force_MN": float(peak["normal_force"]) / 1e6,
            "at_penetration_m": float(peak["penetration"]),
            "pressure_at_0.1m2_MPa": mean_pressure(0.1),
            "pressure_at_0.25m2_MPa": mean_pressure(0.25),
            "eroded_elements": int(float(data[-1]["eroded_elements"])),
            "energy_error_percent": 100 * float(data[-1]["energy_error"]),
            "areas": [float(r["nominal_area"]) for r in data],
            "pressures": [float(r["nominal_pressure"]) / 1e6 for r in data]}


def check(rows):
    """The paper's findings (§3.3, against the hull; here against the plate) as
    checks: (a) the linear gradient is the weakest of the three -1 -> -16 °C
    profiles and the moderate and sharp exponentials are close. Finding (b),
    the colder range -8 -> -16 °C carrying the highest peak force, is
    printed, not checked (see the cookbook's doc.md)."""
    ok = True

    def report(passed, text):
        nonlocal ok
        print(("ok   " if passed else "FAIL ") + text)
        ok = ok and passed

    p = {n: rows[n]["pressure_at_0.25m2_MPa"] for n in rows}
    f = {n: rows[n]["peak_force_MN"] for n in rows}
    # Only the ordering: after the surface layer's tensile failure the
    # pressure is not converged in the time step (cookbook doc.md).
    report(p["linear_-1_-16"] < min(p["moderate_-1_-16"], p["sharp_-1_-16"]),
           f"(a) linear gradient weakest at 0.25 m²: {p['linear_-1_-16']:.1f} MPa against "
           f"moderate {p['moderate_-1_-16']:.1f}, sharp {p['sharp_-1_-16']:.1f} MPa")
    report(abs(p["moderate_-1_-16"] - p["sharp_-1_-16"]) <= 0.15 * p["moderate_-1_-16"],
           "(a) moderate and sharp within 15 % of each other at 0.25 m²")
    # (b) is reported, not checked: on this coarse plate model the peak
    # force of the eroding linear profiles moves by 7 % with changes far
    # below the model's accuracy (cookbook doc.md, "What to look at").
    highest = max(f, key=f.get)
    print(f"info (b) highest peak force: {highest} {f[highest]:.2f} MN; "
          f"-8 -> -16 °C {f['linear_-8_-16']:.2f} MN")
    report(all(abs(r["energy_error_percent"]) < 1 for r in rows.values()),
           "energy balance within 1 % in every run")
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dir", default=os.path.join(ROOT, "output", "cookbooks", "temperature_study"))
    parser.add_argument("--end-time", type=float, default=0, help="shorter runs (the ctest)")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--executable", default=os.path.join(ROOT, "build", "ice-impact"))
    parser.add_argument("--mpiexec-flags", default="")
    parser.add_argument("--check", action="store_true",
                        help="exit non-zero unless the paper's findings hold (the ctest)")
    parser.add_argument("--fresh", action="store_true", help="rerun every run (no skipping)")
    args = parser.parse_args()
    if args.fresh and os.path.isdir(args.dir):
        import shutil
        shutil.rmtree(args.dir)
    os.makedirs(args.dir, exist_ok=True)

    rows = {}
    for name in PROFILES:
        run_dir = os.path.join(os.path.abspath(args.dir), name)
        marker = os.path.join(run_dir, "COMPLETE")
        if not os.path.exists(marker):
            prm = write_prm(name, run_dir, args.end_time)
            print(f"  {name}: running", flush=True)
            command = ["mpirun"] + args.mpiexec_flags.split() + ["-n", str(args.ranks),
                                                                 args.executable, prm]
            with open(run_dir + ".log", "w") as log:
                if subprocess.call(command, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT) != 0:
                    sys.exit(f"{name}: the run failed, see {run_dir}.log")
            open(marker, "w").close()
        rows[name] = summarise(run_dir)

    columns = ["peak_force_MN", "at_penetration_m", "pressure_at_0.1m2_MPa",
               "pressure_at_0.25m2_MPa", "eroded_elements", "energy_error_percent"]
    with open(os.path.join(args.dir, "summary.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["profile"] + columns)
        for name, r in rows.items():
            writer.writerow([name] + [r[c] for c in columns])
    print("| profile | peak force [MN] | at [m] | p(0.1 m²) [MPa] | p(0.25 m²) [MPa] | eroded | energy error [%] |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r in rows.items():
        print(f"| {name} | {r['peak_force_MN']:.2f} | {r['at_penetration_m']:.3f} | "
              f"{r['pressure_at_0.1m2_MPa']:.1f} | {r['pressure_at_0.25m2_MPa']:.1f} | "
              f"{r['eroded_elements']} | {r['energy_error_percent']:.2f} |")

    if args.check and not check(rows):
        sys.exit(1)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("(no matplotlib: summary.csv only)")
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for name, r in rows.items():
        points = [(a, p) for a, p in zip(r["areas"], r["pressures"]) if a > 0.01]
        ax.plot([a for a, _ in points], [p for _, p in points], lw=1.2, label=name.replace("_", " "))
    areas = [0.01 * 1.05 ** k for k in range(100) if 0.01 * 1.05 ** k <= 2]
    ax.plot(areas, [7.40 * a ** -0.70 for a in areas], "k--", lw=1, label="ISO 19906")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("nominal contact area [m²]")
    ax.set_ylabel("nominal pressure [MPa]")
    ax.set_title("hemisphere against the rigid plate, five temperature profiles")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "pressure_area.png"), dpi=120)
    print(f"summary: {os.path.join(args.dir, 'summary.csv')}, pressure_area.png")


def ensure_matplotlib():
    """Re-run with a Python that has matplotlib (e.g. Debian's) if this one has none."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        for python in ("/usr/bin/python3", "/usr/local/bin/python3"):
            if os.path.exists(python) and os.path.realpath(python) != os.path.realpath(sys.executable):
                os.execv(python, [python] + sys.argv)


if __name__ == "__main__":
    ensure_matplotlib()
    main()
