#!/usr/bin/env python3
"""The FPSO collision study of the paper (§3.2-3.3, Figs. 7-11, Table 3;
doc/validation_fpso.md): one command runs the run matrix, skips runs that
are complete, picks up runs that were killed, and writes one summary table
and the figures.

Run matrix (14 runs):
  prism with the linear, moderate and sharp exponential profiles, -1 -> -16 °C
  prism, cube, cone and sphere at constant -1 °C, linear -1 -> -16 °C and
  linear -8 -> -16 °C (the prism's linear -1 -> -16 °C run is shared)

Resolutions:
  paper    the whole 35 m x 26 m segment, 50 mm ice elements (paper §3.1-3.2)
  reduced  a collision window of the hull (two web frames, two platforms),
           0.15 m ice elements; 1 h 48 min for the 14 runs on 2 cores
  segment  the whole segment with the reduced ice and mass scaling: the
           window's effect on a run (doc/validation_fpso.md)

Usage (from anywhere):
  fpso_study.py [--resolution reduced|segment|paper] [--ranks 1] [--jobs 2] [--only CASE,...]
                [--study-dir DIR] [--end-time T] [--report-only]
                [--tensile-failure 'pressure cap']
Writes DIR/<case>.prm, DIR/<case>/ (the run), DIR/<case>.log,
DIR/summary.csv, DIR/table3.md and DIR/*.png; default DIR is
output/fpso_study_<resolution>."""
import argparse
import csv
import os
import re
import subprocess
import sys
import time

from matplotlib_python import ensure_matplotlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PRM = os.path.join(ROOT, "prm", "fpso", "study")
SHAPES = ("prism", "cube", "sphere", "cone")
SHAPE_ORDER = ("cone", "sphere", "prism", "cube")  # by the expected wall time of a run

# name -> (model, surface T, core T, exponential rate)
PROFILES = {
    "constant_-1": ("constant", -1, -1, None),
    "linear_-1_-16": ("linear", -1, -16, None),
    "linear_-8_-16": ("linear", -8, -16, None),
    "moderate_-1_-16": ("exponential", -1, -16, "moderate"),
    "sharp_-1_-16": ("exponential", -1, -16, "sharp"),
}

# Paper Table 3, prism at -8 -> -16 °C: share of the hull's dissipated energy [%].
PAPER_TABLE3 = {"transverse_web_frame": (24.94, 16.44), "outer_plating": (45.94, 56.61),
                "longitudinal_girder": (25.4, 16.16), "platform": (3.72, 10.79)}

# paper: the whole segment and the paper's 50 mm ice. reduced: the two web
# frames, two platforms and three girders nearest the impact (cut edges
# fixed 1.75 m beyond the webs and 0.65 m beyond the platforms), 0.15 m
# ice, and the shells mass-scaled up to 0.16 m so that the ice's step
# (16.6 us for the prism) sets the run's step (doc/validation_fpso.md,
# "Reduced resolution"). segment: the whole segment with the reduced
# resolution's ice and mass scaling, so that it differs from 'reduced' by
# the window alone ("The reduced window"). The paper's prism is meshed in
# rings (doc/running.md, "Shapes"): its kites' cells at the centroid would
# set a step half of what 50 mm cells allow; the reduced study's step is the
# shells', and its results were computed with the kites.
RESOLUTIONS = {"paper": {"window": "false", "ice_size": 0.05, "window_y": 7, "window_z": 5.2,
                         "mass_scaling_length": 0.1, "prism_mesh": "rings"},
               "reduced": {"window": "true", "ice_size": 0.15, "window_y": 3.5, "window_z": 3.25,
                           "mass_scaling_length": 0.16, "prism_mesh": "kites"},
               "segment": {"window": "false", "ice_size": 0.15, "window_y": 3.5, "window_z": 3.25,
                           "mass_scaling_length": 0.16, "prism_mesh": "kites"}}


def cases():
    """(case name, shape, profile) of the run matrix, each once."""
    matrix = [("prism", p) for p in ("linear_-1_-16", "moderate_-1_-16", "sharp_-1_-16")]
    matrix += [(s, p) for s in SHAPES for p in ("constant_-1", "linear_-1_-16", "linear_-8_-16")]
    seen, unique = set(), []
    for shape, profile in matrix:
        if (shape, profile) not in seen:
            seen.add((shape, profile))
            unique.append((f"{shape}_{profile}", shape, profile))
    return unique


def case_prm(shape, profile, resolution, run_dir, end_time, tensile_failure=""):
    model, surface, core, rate = PROFILES[profile]
    res = RESOLUTIONS[resolution]
    parts = [open(os.path.join(PRM, "base.prm")).read(),
             open(os.path.join(PRM, shape + ".prm")).read()]
    exponential = (f"      subsection exponential\n        set Rate = {rate}\n      end\n"
                   if rate else "")
    prism_mesh = (f"        set Cross-section mesh = {res['prism_mesh']}\n" if shape == "prism" else "")
    parts.append(f"""
# Written by scripts/fpso_study.py: profile '{profile}', resolution '{resolution}'.
subsection Bodies
  subsection iceberg
    subsection Shapes
      subsection {shape}
        set Element size = {res['ice_size']}
{prism_mesh}      end
    end
    subsection Temperature profile
      set Model               = {model}
      set Surface temperature = {surface}
      set Core temperature    = {core}
      set Profile depth       = 1.3
{exponential}    end
  end
  subsection hull
    subsection Shapes
      subsection fpso side segment
        set Collision window   = {res['window']}
        set Window half length = {res['window_y']}
        set Window half height = {res['window_z']}
      end
    end
  end
end
subsection Element
  subsection Solid shell
    set Mass scaling length = {res['mass_scaling_length']}
  end
end
subsection Output
  set Directory                 = {run_dir}
  set Overwrite existing output = true
end
""")
    if tensile_failure:
        parts.append(f"""# --tensile-failure: the ice's response to the tensile cut-off (doc/ice_model.md).
subsection Bodies
  subsection iceberg
    subsection Material models
      subsection tsai-wu ice
        subsection Failure
          set Tensile failure = {tensile_failure}
        end
      end
    end
  end
end
""")
    if end_time:
        parts.append(f"subsection Time\n  set End time = {end_time}\nend\n")
    return "\n".join(parts)


def run_case(args, name, shape, profile):
    prm = os.path.join(args.study_dir, name + ".prm")
    run_dir = os.path.join(args.study_dir, name)
    marker = os.path.join(run_dir, "COMPLETE")
    if os.path.exists(marker):
        print(f"  {name}: complete, skipped")
        return True
    text = case_prm(shape, profile, args.resolution, run_dir, args.end_time, args.tensile_failure)
    with open(prm + ".part", "w") as f:
        f.write(text)
    os.replace(prm + ".part", prm)
    # Open MPI binds the ranks of every job to the first cores: side-by-side
    # runs would share one core.
    command = ["mpirun", "--bind-to", "none", "-n", str(args.ranks), args.executable]
    checkpoint = os.path.join(run_dir, "checkpoint")
    if os.path.isdir(checkpoint):
        command += ["--resume", run_dir]
        print(f"  {name}: resuming from its checkpoint")
    else:
        command += [prm]
        print(f"  {name}: running")
    env = dict(os.environ, OMPI_MCA_rmaps_base_oversubscribe="1")
    if os.geteuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    start = time.time()
    with open(os.path.join(args.study_dir, name + ".log"), "a") as log:
        rc = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=ROOT)
    seconds = time.time() - start
    if rc != 0:
        print(f"  {name}: FAILED (exit {rc}, see {name}.log); rerun the study to retry")
        return False
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import structure_response
    structure_response.main(run_dir)
    # A resumed run reports its wall time over all its segments (up to the
    # checkpoints it resumed from).
    with open(os.path.join(args.study_dir, name + ".log")) as log:
        summary = log.read().rsplit("Summary", 1)[-1]
    whole = re.search(r"wall time of the run .*?\(([0-9.eE+]+) s", summary)
    if whole:
        seconds = float(whole.group(1))
    with open(marker, "w") as f:
        f.write(f"wall_seconds={seconds:.1f}\n")
    print(f"  {name}: done in {seconds:.0f} s")
    return True


def read_history(run_dir):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import structure_response
    return structure_response.read(os.path.join(run_dir, "time_history.csv"))


def report(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import structure_response

    rows, histories = [], {}
    for name, shape, profile in cases():
        run_dir = os.path.join(args.study_dir, name)
        if not os.path.exists(os.path.join(run_dir, "COMPLETE")):
            continue
        h = read_history(run_dir)
        histories[name] = h
        row = {"case": name, "shape": shape, "profile": profile}
        row.update(structure_response.summarise(h))
        with open(os.path.join(run_dir, "COMPLETE")) as f:
            row["wall_seconds"] = f.read().strip().split("=")[1]
        rows.append(row)
    if not rows:
        print("no complete runs yet")
        return
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    target = os.path.join(args.study_dir, "summary.csv")
    with open(target + ".part", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    os.replace(target + ".part", target)

    def save(fig, name):
        path = os.path.join(args.study_dir, name)
        fig.tight_layout()
        fig.savefig(path + ".part.png", dpi=120)
        os.replace(path + ".part.png", path)
        plt.close(fig)

    def figure(names, x_key, x_label, title, file):
        present = [n for n in names if n in histories]
        if not present:
            return
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        for n in present:
            ax.plot(histories[n][x_key], histories[n]["ice_internal_ratio"], lw=1.3,
                    label=n.replace("_", " "))
        ax.set_xlabel(x_label)
        ax.set_ylabel("ice internal / all internal")
        ax.set_ylim(0, 1)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, file)

    ranges = ("constant_-1", "linear_-1_-16", "linear_-8_-16")
    figure([f"prism_{p}" for p in ("linear_-1_-16", "moderate_-1_-16", "sharp_-1_-16")],
           "hull_deformation", "hull deformation [m]",
           "prism, three gradients (paper Fig. 7)", "fig7_gradients.png")
    figure([f"{s}_{p}" for s in ("prism", "cube") for p in ranges], "penetration_depth",
           "penetration depth [m]", "prism and cube, three ranges (paper Fig. 8)",
           "fig8_prism_cube.png")
    figure([f"{s}_{p}" for s in ("cone", "sphere") for p in ranges], "penetration_depth",
           "penetration depth [m]", "cone and sphere, three ranges (paper Fig. 11)",
           "fig11_cone_sphere.png")

    table = ["| component | 0.5 m ours | 0.5 m paper | 1 m ours | 1 m paper |",
             "|---|---|---|---|---|"]
    source = next((r for r in rows if r["case"] == "prism_linear_-8_-16"), None)
    for component, (paper_half, paper_one) in PAPER_TABLE3.items():
        def ours(depth):
            if source is None:
                return "–"
            v = source.get(f"share_{component}_at_{depth:g}m_percent", "")
            return f"{v:.2f}" if isinstance(v, float) else "–"
        table.append(f"| {component.replace('_', ' ')} | {ours(0.5)} | {paper_half} | "
                     f"{ours(1.0)} | {paper_one} |")
    with open(os.path.join(args.study_dir, "table3.md"), "w") as f:
        f.write("Share of the hull's dissipated energy [%], prism at -8 -> -16 °C "
                "(paper Table 3)\n\n" + "\n".join(table) + "\n")
    print(f"summary: {target}, table3.md, fig7_gradients.png, fig8_prism_cube.png, "
          f"fig11_cone_sphere.png in {args.study_dir}")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--resolution", choices=sorted(RESOLUTIONS), default="reduced")
    parser.add_argument("--ranks", type=int, default=1, help="MPI ranks of each run")
    parser.add_argument("--jobs", type=int, default=2,
                        help="runs at once (ranks x jobs = cores; independent runs scale "
                             "better than ranks of one run)")
    parser.add_argument("--only", default="", help="comma-separated case names")
    parser.add_argument("--study-dir", default="")
    parser.add_argument("--end-time", type=float, default=0,
                        help="override the 1 s of the paper (for smoke runs)")
    parser.add_argument("--executable", default=os.path.join(ROOT, "build", "ice-impact"))
    parser.add_argument("--report-only", action="store_true")
    parser.add_argument("--tensile-failure", default="",
                        help="the ice's 'Failure/Tensile failure' (default: the model's "
                             "'erode'); e.g. 'pressure cap' for the sensitivity run of "
                             "doc/validation_fpso.md, or 'erode (crack speed)' (its own "
                             "default study folder)")
    args = parser.parse_args()
    if not args.study_dir:
        suffix = "_" + re.sub(r"[^a-z0-9]+", "_", args.tensile_failure).strip("_") \
            if args.tensile_failure else ""
        args.study_dir = os.path.join(ROOT, "output", f"fpso_study_{args.resolution}{suffix}")
    args.study_dir = os.path.abspath(args.study_dir)
    os.makedirs(args.study_dir, exist_ok=True)
    selected = [c for c in cases() if not args.only or c[0] in args.only.split(",")]
    if args.only and len(selected) != len(args.only.split(",")):
        sys.exit("--only: unknown case; the cases are " + ", ".join(c[0] for c in cases()))
    ok = True
    if not args.report_only:
        print(f"FPSO study, {args.resolution} resolution, {len(selected)} run(s) in {args.study_dir}")
        start = time.time()
        from concurrent.futures import ThreadPoolExecutor
        # Longest runs first, so that the last ones finish together: the
        # cone's and the sphere's steps are the shortest (table in
        # doc/validation_fpso.md, "Reduced resolution").
        queue = sorted(selected, key=lambda c: SHAPE_ORDER.index(c[1]))
        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            results = list(pool.map(lambda c: run_case(args, *c), queue))
        ok = all(results)
        print(f"study wall time {time.time() - start:.0f} s ({args.jobs} run(s) at once, "
              f"{args.ranks} rank(s) each)")
    report(args)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    ensure_matplotlib("fpso_study.py")
    main()
