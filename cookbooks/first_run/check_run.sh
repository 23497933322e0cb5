#!/bin/sh
# Cookbook check (ctest cookbook_first_run): the README's default scenario
# (prm/sphere_rigid_plate_quick.prm) to 60 mm of crushing, on 2 MPI ranks.
# Independent references: the nominal pressure at 0.1 m^2 lies within a
# factor of two of the ISO 19906 design curve 7.40 A^-0.70 MPa (37.1 MPa
# at 0.1 m^2), the agreement the paper's Fig. 5 reports for small areas;
# the energy account closes to 1 %; the outputs the cookbook explains
# exist.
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
# time_history.csv columns: 8 nominal_area, 10 nominal_pressure, 21 energy_error.
awk -F, 'NR == 1 { next }
         { a = $8; if (a >= 0.09 && a <= 0.11) { s += $10; n++ } e = $21 }
         END {
           ok = 1
           if (n == 0) { print "FAIL no row at A = 0.1 m^2 +- 10 %"; exit 1 }
           p = s / n / 1e6; iso = 7.40 * exp(-0.70 * log(0.1))
           if (p < 0.5 * iso || p > 2 * iso) { ok = 0; printf "FAIL " } else printf "ok   "
           printf "nominal pressure %.1f MPa at 0.1 m^2, ISO 19906 %.1f MPa (ratio %.2f)\n", p, iso, p / iso
           if ((e < 0 ? -e : e) > 0.01) { ok = 0; printf "FAIL " } else printf "ok   "
           printf "energy error %.2g of the external work\n", e
           exit ok ? 0 : 1
         }' $work/output/time_history.csv || ok=1
exit $ok
