#!/bin/sh
# A run killed with SIGKILL (no chance to clean up) resumes from its last
# checkpoint and finishes with the same result (doc/running.md, "Checkpoint
# and restart"): the spherical iceberg struck by the rigid plate, with
# erosion and single-surface contact, checkpointing every 100 steps, is
# killed as soon as its first checkpoint exists, resumed with
# 'ice-impact --resume', and its time_history.csv must be identical, row by
# row and digit by digit, to that of an uninterrupted run.
# Usage: restart_after_sigkill.sh ICE-IMPACT [MPIEXEC ARGS...]
set -u
exe=$1
shift
fail() {
  echo "FAILED $*"
  exit 1
}
rm -rf restart_after_sigkill && mkdir restart_after_sigkill && cd restart_after_sigkill || exit 1
write_prm() {
  cat > "$1.prm" <<PRM
set Mode = collision
subsection Bodies
  subsection iceberg
    set Shape = sphere
    subsection Shapes
      subsection sphere
        set Radius = 1
        set Element size = 0.2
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
end
subsection Contact
  set Interfaces = rigid plate, single surface
  subsection rigid plate
    set Point = 0, 0, -1
    set Velocity = 0, 0, 4
  end
end
subsection Time
  set End time = 0.04
end
subsection Checkpoint
  set Interval = 100 steps
end
subsection Output
  set Directory = $1
  set Plots = false
  set Time history interval = 5
  set VTU interval = 0.01
end
PRM
}
write_prm uninterrupted
write_prm killed
"$@" "$exe" uninterrupted.prm > uninterrupted.log 2>&1 || fail "uninterrupted run (see uninterrupted.log)"

"$@" "$exe" killed.prm > killed.log 2>&1 &
pid=$!
while [ ! -f killed/checkpoint/solver.txt ]; do
  kill -0 $pid 2> /dev/null || fail "the run ended before its first checkpoint"
  sleep 0.05
done
kill -KILL $pid
wait $pid 2> /dev/null
[ -f killed/design_curves.csv ] && fail "the run finished before it was killed: make it longer"
rows_at_kill=$(wc -l < killed/time_history.csv)
rows_total=$(wc -l < uninterrupted/time_history.csv)
[ "$rows_at_kill" -lt "$rows_total" ] || fail "killed run already complete"
echo "OK    killed after the first checkpoint ($rows_at_kill of $rows_total rows written)"

"$@" "$exe" --resume killed > resumed.log 2>&1 || fail "resume (see resumed.log)"
grep -q "Resuming from the checkpoint" resumed.log || fail "resume message"
cmp -s uninterrupted/time_history.csv killed/time_history.csv ||
  { diff uninterrupted/time_history.csv killed/time_history.csv | head -5; fail "time histories differ"; }
echo "OK    resumed run's time_history.csv is identical to the uninterrupted run's ($rows_total rows)"
grep -c "<DataSet" killed/solution.pvd > killed.n
grep -c "<DataSet" uninterrupted/solution.pvd > uninterrupted.n
cmp -s killed.n uninterrupted.n || fail "solution.pvd lists a different number of snapshots"
echo "OK    solution.pvd lists the same $(cat killed.n) snapshots"
# The wall time of the run: the segment since the resume plus the one up to
# the checkpoint, which the checkpoint's run state holds.
segment=$(sed -n 's/.*wall time  .*(\([0-9.e+]*\) s since the resume).*/\1/p' resumed.log)
whole=$(sed -n 's/.*wall time of the run .*(\([0-9.e+]*\) s, .*/\1/p' resumed.log)
[ -n "$segment" ] && [ -n "$whole" ] || fail "the resumed run's summary gives both wall times"
awk -v s="$segment" -v w="$whole" 'BEGIN { exit !(w > s) }' ||
  fail "the run's wall time ($whole s) exceeds the segment's ($segment s)"
echo "OK    the resumed run reports its wall time over both segments"
cd .. && rm -rf restart_after_sigkill
