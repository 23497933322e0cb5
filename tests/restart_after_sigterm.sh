#!/bin/sh
# A run stopped by SIGTERM at an arbitrary step (no checkpoint interval:
# the signal writes the checkpoint) and resumed with 'ice-impact --resume'
# ends with a time_history.csv identical, row by row and digit by digit,
# to that of an uninterrupted run (doc/running.md, "Checkpoint and
# restart"). The scenario has everything whose state a resume must carry:
# an eroding iceberg in self-contact (single surface), a heavy elastic
# plate one element thick that strikes it through two-surface contact, and
# a ramped pressure on the plate (its last forces enter the next step's
# work), a second VTU series (its schedule and snapshot list), and the
# default non-local failure criterion updated every third step (the
# averaged values of the last update are part of the state). The signal
# comes once 100 elements have eroded, while erosion goes on. On 2 ranks a
# node may belong to a rank only through cells whose elements have eroded;
# a resume that dropped their nodal values gave the other rank's element a
# stale node and turned it inside out. A second part resumes the scenario
# with the paper's local criterion from a checkpoint at step 2000 (below).
# Usage: restart_after_sigterm.sh ICE-IMPACT [MPIEXEC ARGS...]
set -u
exe=$1
shift
fail() {
  echo "FAILED $*"
  exit 1
}
work=restart_after_sigterm.$$
rm -rf "$work" && mkdir "$work" && cd "$work" || exit 1
write_prm() {
  cat > "$1.prm" <<PRM
set Mode = collision
subsection Bodies
  set Names = iceberg, plate
  subsection iceberg
    set Shape = sphere
    subsection Shapes
      subsection sphere
        set Radius = 1
        set Element size = 0.15
      end
    end
    subsection Material models
      subsection tsai-wu ice
        subsection Failure
          set Initial failure strain = 0.005
        end
      end
    end
    subsection Boundary conditions
      set Fixed nodes = boundary 1
    end
  end
  subsection plate
    set Shape = block
    set Material model = linear elastic
    subsection Material models
      subsection linear elastic
        # Heavy, so that it crushes the ice instead of bouncing off it.
        set Density = 100000
      end
    end
    subsection Shapes
      subsection block
        set Size = 1.2, 1.2, 0.1
        set Origin = -0.6, -0.6, -1.11
        set Element size = 0.1
      end
    end
    subsection Boundary conditions
      set Initial velocity = 0, 0, 6
      set Pressure boundaries = 4
      set Pressure = 2e6 * min(t / 0.01, 1)
    end
  end
end
subsection Contact
  set Interfaces = single surface, two surface
  subsection two surface
    set Bodies = plate, iceberg
  end
end
subsection Time
  set End time = 0.07
end
subsection Erosion
  set Nonlocal interval = 3
end
subsection Checkpoint
  set Interval = 0
end
subsection Output
  set Directory = $1
  set Plots = false
  set Time history interval = 5
  set VTU interval = 0.01
  set Additional VTU series = plate: 0.005: displacement: plate
end
PRM
}
write_prm uninterrupted
write_prm stopped
"$@" "$exe" uninterrupted.prm > uninterrupted.log 2>&1 || fail "uninterrupted run (see uninterrupted.log)"

# The column of the eroded elements, by name.
column=$(head -1 uninterrupted/time_history.csv | tr , '\n' | grep -n '^eroded_elements$' | cut -d: -f1)
[ -n "$column" ] || fail "time_history.csv has no eroded_elements column"
"$@" "$exe" stopped.prm > stopped.log 2>&1 &
pid=$!
while ! awk -F, -v c="$column" 'NR > 1 && $c >= 100 { found = 1 } END { exit !found }' \
  stopped/time_history.csv 2> /dev/null; do
  kill -0 $pid 2> /dev/null || fail "the run ended before 100 elements eroded"
  sleep 0.02
done
# Under a launcher the signal goes to the program's processes, as a batch
# scheduler sends it to every task: mpirun forwards a SIGTERM only after about a second,
# and this run may have ended by then.
if [ $# -gt 0 ]; then pkill -TERM -P $pid; else kill -TERM $pid; fi
wait $pid
status=$?
[ "$status" -ne 0 ] || fail "the stopped run exits with 0: it finished before the signal, make it longer"
grep -q "stopped by signal 15" stopped.log || fail "the stopped run does not name the signal (see stopped.log)"
[ -f stopped/checkpoint/solver.txt ] || fail "the signal wrote no checkpoint"
step=$(sed -n 's/.*checkpoint at t = .* (step \([0-9]*\)).*/\1/p' stopped.log)
rows_at_stop=$(wc -l < stopped/time_history.csv)
rows_total=$(wc -l < uninterrupted/time_history.csv)
[ "$rows_at_stop" -lt "$rows_total" ] || fail "stopped run already complete"
echo "OK    stopped by SIGTERM while eroding (a checkpoint at the step of the signal)"

"$@" "$exe" --resume stopped > resumed.log 2>&1 || fail "resume from step $step (see resumed.log)"
cmp -s uninterrupted/time_history.csv stopped/time_history.csv ||
  { diff uninterrupted/time_history.csv stopped/time_history.csv | head -3 | cut -c1-200
    fail "time histories differ after a resume from step $step"; }
echo "OK    resumed run's time_history.csv is identical to the uninterrupted run's ($rows_total rows)"
for series in solution plate; do
  grep "<DataSet" "uninterrupted/$series.pvd" > uninterrupted.list
  grep "<DataSet" "stopped/$series.pvd" > stopped.list
  cmp -s uninterrupted.list stopped.list || fail "$series.pvd lists other snapshots after the resume"
done
echo "OK    solution.pvd and plate.pvd list the same snapshots, at the same times"

# A resume from a chosen step, before a removal that moves nodes to new
# owners: the scenario with the paper's local criterion, whose removals
# begin soon after the step of the checkpoint. The removals carry each
# node's contact history (last forces, spring states) to its new DoF and
# owner; a removal that read this rank's ghost entries instead of the
# owners' values carried what the resume had put there (the owners'
# values at the checkpoint) where the uninterrupted run had what its own
# history left, and on 2 ranks the resumed run booked 30 J of contact
# work at t = 0.060 s that the uninterrupted one did not.
local_prm() {
  write_prm "$1"
  sed -i -e 's/^\( *\)set Initial failure strain = 0.005/&\n\1set Nonlocal length = 0/' \
    -e '/set Nonlocal interval = 3/d' "$1.prm"
}
local_prm local_uninterrupted
local_prm local_stopped
sed -i -e 's/set Interval = 0/set Interval = 2000 steps/' -e 's/set End time = 0.07/set End time = 0.028/' local_stopped.prm
grep -q "Nonlocal length = 0" local_uninterrupted.prm || fail "the local scenario has no 'Nonlocal length = 0'"
"$@" "$exe" local_uninterrupted.prm > local_uninterrupted.log 2>&1 || fail "local uninterrupted run (see local_uninterrupted.log)"
"$@" "$exe" local_stopped.prm > local_stopped.log 2>&1 || fail "local run to the checkpoint (see local_stopped.log)"
grep -q "checkpoint at .*(step 2000)" local_stopped.log || fail "no checkpoint at step 2000 (see local_stopped.log)"
sed -i 's/\(set End time *=\) *[0-9.e+-]*/\1 0.07/' local_stopped/parameters.prm
"$@" "$exe" --resume local_stopped > local_resumed.log 2>&1 || fail "resume from step 2000 (see local_resumed.log)"
cmp -s local_uninterrupted/time_history.csv local_stopped/time_history.csv ||
  { diff local_uninterrupted/time_history.csv local_stopped/time_history.csv | head -3 | cut -c1-200
    fail "local criterion: time histories differ after a resume from step 2000"; }
echo "OK    local criterion, resumed from step 2000: time_history.csv identical ($(wc -l < local_uninterrupted/time_history.csv) rows)"
cd .. && rm -rf "$work"
