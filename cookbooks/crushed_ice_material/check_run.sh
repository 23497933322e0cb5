#!/bin/sh
# Cookbook check (ctest cookbook_crushed_ice_run): the cookbook's run,
# shortened to 0.05 s (0.1 m of crushing), through ice-impact with the
# plugin loaded from its 'Additional shared libraries' entry. Independent
# references: the residual model never erodes; the energy account closes;
# the nominal pressure under the plate at the end is at or above the unconfined
# Mohr-Coulomb strength 2 c cos(phi) / (1 - sin(phi)) = 1.732 MPa
# (confinement only raises it).
#   check_run.sh ICE_IMPACT LIBRARY.so SOURCE_DIR
set -e
exe=$1 library=$2 here=$3
work=cookbook_crushed_ice_run
rm -rf $work && mkdir -p $work
sed -e "s#^set Additional shared libraries = .*#set Additional shared libraries = $library#" \
    -e "s#^  set End time = .*#  set End time = 0.05#" \
    -e "s#set Directory  *= .*#set Directory = $work/output#" \
    -e "s#set Plots *= .*##" \
    "$here/sphere_crushed_ice.prm" > $work/run.prm
mpirun ${MPIEXEC_PREFLAGS} -n 2 "$exe" $work/run.prm > $work/log.txt 2>&1 || { cat $work/log.txt; exit 1; }
# time_history.csv columns, found by name: nominal_pressure, external_work,
# energy_error (relative to the external work), eroded_elements.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         { p = $col["nominal_pressure"]; e = $col["energy_error"]; n = $col["eroded_elements"]
           w = $col["external_work"] }
         END {
           ok = 1
           if (n != 0) { print "FAIL eroded elements " n " (the residual model never fails)"; ok = 0 }
           else print "ok   no element eroded"
           if (w <= 0 || (e < 0 ? -e : e) > 1e-3) { print "FAIL energy error " e " of the external work " w " J"; ok = 0 }
           else print "ok   energy error " e " (relative) of the external work " w " J"
           if (p < 1.732e6) { print "FAIL final nominal pressure " p " Pa below 1.732 MPa"; ok = 0 }
           else printf "ok   nominal pressure at 0.1 m crushing %.3f MPa >= the unconfined strength 1.732 MPa\n", p / 1e6
           exit ok ? 0 : 1
         }' $work/output/time_history.csv
