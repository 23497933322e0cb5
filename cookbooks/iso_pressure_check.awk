# Checks a rigid-plate run's time_history.csv against independent
# references: the nominal pressure at 0.1 m^2 lies within a factor of two of
# the ISO 19906 design curve 7.40 A^-0.70 MPa (37.1 MPa at 0.1 m^2), the
# agreement the paper's Fig. 5 reports for small areas, and the energy
# account closes to 1 % of the external work. Exit status 0 when both hold.
#   awk -F, -f iso_pressure_check.awk time_history.csv
# Columns by their names in the header: nominal_area, nominal_pressure,
# energy_error.
NR == 1 { for (i = 1; i <= NF; i++) column[$i] = i; next }
{ a = $column["nominal_area"]; if (a >= 0.09 && a <= 0.11) { s += $column["nominal_pressure"]; n++ }
  e = $column["energy_error"] }
END {
  ok = 1
  if (n == 0) { print "FAIL no row at A = 0.1 m^2 +- 10 %"; exit 1 }
  p = s / n / 1e6; iso = 7.40 * exp(-0.70 * log(0.1))
  if (p < 0.5 * iso || p > 2 * iso) { ok = 0; printf "FAIL " } else printf "ok   "
  printf "nominal pressure %.1f MPa at 0.1 m^2, ISO 19906 %.1f MPa (ratio %.2f)\n", p, iso, p / iso
  if ((e < 0 ? -e : e) > 0.01) { ok = 0; printf "FAIL " } else printf "ok   "
  printf "energy error %.2g of the external work\n", e
  exit ok ? 0 : 1
}
