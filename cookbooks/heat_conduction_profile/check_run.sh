#!/bin/sh
# Cookbook check (ctest cookbook_heat_conduction_run): the cookbook's run,
# 0.3 m of crushing, through ice-impact with the plugin loaded from its
# 'Additional shared libraries' entry, on 2 MPI ranks. Independent
# references (../iso_pressure_check.awk): the nominal pressure at 0.1 m^2
# within a factor of two of the ISO 19906 design curve, the energy account
# closed to 1 %.
#   check_run.sh ICE_IMPACT LIBRARY.so SOURCE_DIR
set -e
exe=$1 library=$2 root=$3
work=cookbook_heat_conduction_run
rm -rf $work && mkdir -p $work
sed -e "s#^set Additional shared libraries = .*#set Additional shared libraries = $library#" \
    -e "s#set Directory  *= .*#set Directory = $work/output#" \
    "$root/cookbooks/heat_conduction_profile/sphere_heat_conduction.prm" > $work/run.prm
mpirun ${MPIEXEC_PREFLAGS} -n 2 "$exe" $work/run.prm > $work/log.txt 2>&1 || { cat $work/log.txt; exit 1; }
awk -F, -f "$root/cookbooks/iso_pressure_check.awk" $work/output/time_history.csv
