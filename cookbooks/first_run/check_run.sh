#!/bin/sh
# Cookbook check (ctest cookbook_first_run): the README's default scenario
# (prm/sphere_rigid_plate_quick.prm) to 60 mm of crushing, on 2 MPI ranks.
# Independent references (../iso_pressure_check.awk): the nominal pressure
# at 0.1 m^2 within a factor of two of the ISO 19906 design curve, the
# energy account closed to 1 %; and the outputs the cookbook explains exist.
#   check_run.sh ICE_IMPACT SOURCE_DIR
set -e
exe=$1 root=$2
work=cookbook_first_run
rm -rf $work && mkdir -p $work
sed -e "s#^  set End time = .*#  set End time = 0.03#" \
    -e "s#set Directory  *= .*#set Directory = $work/output#" \
    "$root/prm/sphere_rigid_plate_quick.prm" > $work/run.prm
mpirun ${MPIEXEC_PREFLAGS} -n 2 "$exe" $work/run.prm > $work/log.txt 2>&1 || { cat $work/log.txt; exit 1; }
ok=0
for f in time_history.csv solution.pvd parameters.prm; do
  if [ -s $work/output/$f ]; then echo "ok   wrote $f"; else echo "FAIL no $f"; ok=1; fi
done
awk -F, -f "$root/cookbooks/iso_pressure_check.awk" $work/output/time_history.csv || ok=1
exit $ok
