#!/bin/sh
# Cookbook check (ctest cookbook_own_hull): the hull panel of a Gmsh shell
# model struck by a Gmsh-meshed ice block, to 0.12 s on 2 MPI ranks. With
# gmsh installed the two .geo files are meshed afresh and used; otherwise
# the committed .msh files. Independent references: the panel's steel mass
# equals that of panel.geo's drawing, rho (A_side t_side + A_bilge t_bilge
# + 3 L (d - t_side/2) t_stiffener), within 0.5 % (the bilge is 16 chords
# of its arc; a stiffener stands on the shell's face), the energy account
# closes to 1 %; the components carry the file's names in the log,
# time_history.csv and the energy plot, and every part takes up energy.
#   check_run.sh ICE_IMPACT SOURCE_DIR
set -e
exe=$1 root=$2
here=$root/cookbooks/own_hull
work=cookbook_own_hull
rm -rf $work && mkdir -p $work
panel=$here/panel.msh growler=$here/growler.msh
if command -v gmsh > /dev/null 2>&1; then
  gmsh -2 "$here/panel.geo" -format msh22 -o $work/panel.msh > $work/gmsh.txt 2>&1
  gmsh -3 "$here/growler.geo" -format msh22 -o $work/growler.msh >> $work/gmsh.txt 2>&1
  panel=$work/panel.msh growler=$work/growler.msh
  echo "ok   meshed panel.geo and growler.geo with $(gmsh --version 2>&1 | head -1)"
else
  echo "ok   gmsh not installed: the committed panel.msh and growler.msh"
fi
sed -e "s#set End time = .*#set End time = 0.12#" \
    -e "s#set Directory  *= .*#set Directory = $work/output#" \
    -e "s#set File = cookbooks/own_hull/panel.msh#set File = $panel#" \
    -e "s#set File = cookbooks/own_hull/growler.msh#set File = $growler#" \
    "$here/own_hull.prm" > $work/run.prm
mpirun ${MPIEXEC_PREFLAGS} -n 2 "$exe" $work/run.prm > $work/log.txt 2>&1 || { cat $work/log.txt; exit 1; }
ok=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; ok=1; fi; }
check "the log names the parts with their thickness" \
  "grep -q 'side shell (600, t = 20 mm), bilge strake (480, t = 25 mm), stiffeners (180, t = 12 mm)' $work/log.txt"
mass=$(sed -n 's/.*solid shells: mass \([0-9.e+]*\) kg.*/\1/p' $work/log.txt)
check "panel mass $mass kg = 7890 (6 m² x 0.020 + 1.5 pi m² x 0.025 + 9 m x 0.19 m x 0.012) within 0.5 %" \
  "awk -v m=$mass 'BEGIN { r = 7890 * (6 * 0.020 + 1.5 * 3.14159265358979 * 0.025 + 9 * 0.19 * 0.012); exit !(m > 0.995 * r && m < 1.005 * r) }'"
for f in time_history.csv structure_response.csv component_energies.png; do
  check "wrote $f" "[ -s $work/output/$f ]"
done
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
         { last = $0 }
         END { split(last, v, ",");
               e = v[c["energy_error"]]; s = v[c["internal:panel/side_shell"]]; b = v[c["internal:panel/bilge_strake"]];
               f = v[c["internal:panel/stiffeners"]]; good = e < 0.01 && e > -0.01 && s > 0 && b > 0 && f > 0;
               printf "%s  energy balance %.2g %%, side shell %.3g J, bilge strake %.3g J, stiffeners %.3g J\n",
                      good ? "ok  " : "FAIL", 100 * e, s, b, f;
               exit !good }' $work/output/time_history.csv || ok=1
exit $ok
