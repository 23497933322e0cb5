#!/usr/bin/env python3
"""ctest fpso_study_runner: scripts/fpso_study.py end to end on one case of
the run matrix (the prism at -8 -> -16 °C, reduced resolution) shortened
to 0.06 s (the first 10 ms of contact), 1 MPI rank.

Checks, each against a value computed here from the run's own CSV columns
(independently of structure_response.py and of the solver's bookkeeping):
- the run completes, its COMPLETE marker and summary.csv row are written;
- ice_internal_ratio = the iceberg's internal + eroded energy over the
  same sum over all components, at every row (to the CSV's 1e-6);
- the hull deformation is positive once contact has started;
- a second invocation skips the complete run and leaves its results;
- table3.md lists the paper's four components;
- the cookbook's cookbooks/fpso_collision/prm file is this case's parameter
  file (comments and the output folder aside), so the cookbook cannot
  drift from the study;
- the 'segment' resolution's parameter file differs from the 'reduced'
  one's in `Collision window` alone, so that comparing the two measures
  the window's effect and nothing else.

    fpso_study_runner.py ICE_IMPACT SOURCE_DIR"""
import csv
import os
import shutil
import subprocess
import sys

exe, root = sys.argv[1], sys.argv[2]
study = os.path.abspath("fpso_study_runner")
shutil.rmtree(study, ignore_errors=True)
case = "prism_linear_-8_-16"
command = [sys.executable, os.path.join(root, "scripts", "fpso_study.py"), "--only", case,
           "--end-time", "0.06", "--study-dir", study, "--ranks", "1", "--jobs", "1",
           "--executable", exe]
ok = True


def check(passed, text):
    global ok
    print(("ok   " if passed else "FAIL ") + text)
    ok = ok and passed


first = subprocess.run(command, capture_output=True, text=True)
check(first.returncode == 0, "the study runner finishes (exit %d)" % first.returncode)
if first.returncode != 0:
    print(first.stdout, first.stderr)
    for log in [os.path.join(study, case + ".log")]:
        if os.path.exists(log):
            print(open(log).read()[-3000:])
    sys.exit(1)
run = os.path.join(study, case)
check(os.path.exists(os.path.join(run, "COMPLETE")), "COMPLETE marker written")
with open(os.path.join(study, "summary.csv")) as f:
    summary = list(csv.DictReader(f))
check([r["case"] for r in summary] == [case], "summary.csv has the one case")

with open(os.path.join(run, "time_history.csv")) as f:
    rows = list(csv.DictReader(f))
hull = [c[len("internal:"):] for c in rows[0] if c.startswith("internal:hull/")]
check(len(hull) == 5, "five hull components in the CSV: " + ", ".join(hull))
worst, touched = 0.0, False
for r in rows:
    ice = float(r["internal:iceberg"]) + float(r["eroded:iceberg"])
    total = ice + sum(float(r["internal:" + p]) + float(r["eroded:" + p]) for p in hull)
    expected = ice / total if total > 0 else 0.0
    worst = max(worst, abs(float(r["ice_internal_ratio"]) - expected))
    touched = touched or float(r["contact_nodes:two_surface"]) > 0
check(worst <= 1e-6, "ice_internal_ratio = ice / all internal at every row (worst %.1e)" % worst)
check(touched and float(rows[-1]["hull_deformation"]) > 0,
      "contact made and the hull deformed (%.4f m)" % float(rows[-1]["hull_deformation"]))

second = subprocess.run(command, capture_output=True, text=True)
check(second.returncode == 0 and "complete, skipped" in second.stdout,
      "a second invocation skips the complete run")
table = open(os.path.join(study, "table3.md")).read()
check(all(c in table for c in ("transverse web frame", "outer plating", "longitudinal girder",
                               "platform")), "table3.md lists the paper's four components")


def entries(path):
    """The prm file's statements, without comments, blank lines and the output folder."""
    kept = []
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if line and not line.startswith("set Directory"):
            kept.append(line)
    return kept


cookbook = os.path.join(root, "cookbooks", "fpso_collision", "prism_cold.prm")
generated = entries(os.path.join(study, case + ".prm"))
# The runner appends the shortened end time as a last block: drop it.
if generated[-3:] == ["subsection Time", "set End time = 0.06", "end"]:
    generated = generated[:-3]
check(entries(cookbook) == generated, "the cookbook's prism_cold.prm is the study's " + case)

sys.path.insert(0, os.path.join(root, "scripts"))
import fpso_study  # noqa: E402


def resolution_entries(resolution):
    path = os.path.join(study, resolution + ".prm")
    with open(path, "w") as f:
        f.write(fpso_study.case_prm("prism", "linear_-8_-16", resolution, study, 0))
    return entries(path)


reduced, segment = resolution_entries("reduced"), resolution_entries("segment")
changed = [(a, b) for a, b in zip(reduced, segment) if a != b]
check(len(reduced) == len(segment) and
      changed == [("set Collision window   = true", "set Collision window   = false")],
      "'segment' differs from 'reduced' in the collision window alone: %s" % changed)
sys.exit(0 if ok else 1)
