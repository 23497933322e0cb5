#!/bin/sh
# Cookbook check (ctest cookbook_rigid_sphere_run): the cookbook's run,
# shortened to 0.03 s (60 mm of travel, past the peak force), through
# ice-impact with the plugin loaded from its 'Additional shared libraries'
# entry, on 2 MPI ranks. Checks: the sphere loads the ice (its CSV columns
# exist, the force peaks above 1 MN) and the energy account, in which the
# sphere's work is the external work, closes to 1 %. The interface's
# independent verification is Hertz (cookbook_rigid_sphere_hertz).
#   check_run.sh ICE_IMPACT LIBRARY.so SOURCE_DIR
set -e
exe=$1 library=$2 here=$3
work=cookbook_rigid_sphere_run
rm -rf $work && mkdir -p $work
sed -e "s#^set Additional shared libraries = .*#set Additional shared libraries = $library#" \
    -e "s#^  set End time = .*#  set End time = 0.03#" \
    -e "s#set Directory  *= .*#set Directory = $work/output#" \
    "$here/bow_sphere.prm" > $work/run.prm
mpirun ${MPIEXEC_PREFLAGS} -n 2 "$exe" $work/run.prm > $work/log.txt 2>&1 || { cat $work/log.txt; exit 1; }
# Columns by name: normal_force, external_work, energy_error, contact_energy:rigid_sphere.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         { f = $col["normal_force"]; if (f > peak) peak = f; e = $col["energy_error"]; w = $col["external_work"] }
         END {
           ok = 1
           if (!("contact_energy:rigid_sphere" in col)) { print "FAIL no column contact_energy:rigid_sphere"; ok = 0 }
           else print "ok   the sphere has its energy column"
           if (peak < 1e6) { ok = 0; printf "FAIL " } else printf "ok   "
           printf "peak force %.2f MN\n", peak / 1e6
           if (w <= 0 || (e < 0 ? -e : e) > 0.01) { ok = 0; printf "FAIL " } else printf "ok   "
           printf "energy error %.2g of the sphere'"'"'s work %.4g J\n", e, w
           exit ok ? 0 : 1
         }' $work/output/time_history.csv
