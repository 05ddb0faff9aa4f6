#!/bin/sh
# Turns the finished table builds into the shipped family tables and their checks, in one go:
#   scripts/finish_tables.sh [BUILD_DIR [FAMILY...]]   (default build/, both families)
# A family built to its target by gp_sweep build (precompute/sweeps/tables_FAMILY.v3.sweep, its
# table in runs/tables_v3/) ships from that build; a family not rebuilt yet from its v2 sweep.
# For each family: the table written from the runs on disk (gp_sweep build --table-only, or
# gp_sweep table; both refuse a node without a counted run), grainpack table validate and loo,
# the comparison with docs/validation/experiments.csv at the experiments' St
# (scripts/table_vs_experiments.py) and, for a rebuilt table, with the v2 table it replaces
# (scripts/compare_tables.py); then tables/SHA256SUMS anew and the pictures of the tables
# (scripts/pictures.py draw g_vs_st g_vs_chi_by_st). Reconfigure and rebuild afterwards:
# the tables are then compiled in and the dendritic one is the library's default (tables/README.md).
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
families=${*:-dendritic globular}
mkdir -p docs/tables
for fam in $families; do
  case $fam in dendritic|globular) ;; *) echo "finish_tables.sh: family must be dendritic or globular, got '$fam'" >&2; exit 2 ;; esac
  table=tables/dem_$fam.v2.csv
  if [ -f runs/tables_v3/dem_$fam.v2.csv ]; then
    "$build/precompute/gp_sweep" build precompute/sweeps/tables_$fam.v3.sweep --target-se 0.004 --table-only
    cp runs/tables_v3/dem_$fam.v2.csv "$table"
    /usr/bin/python3 scripts/compare_tables.py "$table" runs/tables_bulk/dem_$fam.v2.csv "$build/tools/grainpack" \
      > docs/tables/v3_vs_v2_$fam.md || echo "$table: some nodes differ from the v2 table beyond the check (docs/tables/v3_vs_v2_$fam.md)"
  else
    "$build/precompute/gp_sweep" table precompute/sweeps/tables_$fam.sweep
  fi
  "$build/tools/grainpack" table validate "$table"
  "$build/tools/grainpack" table loo "$table" > docs/tables/loo_$fam.md
  /usr/bin/python3 scripts/table_vs_experiments.py "$table" docs/validation/experiments.csv "$build/tools/grainpack" \
    > docs/tables/vs_experiments_$fam.md || echo "$table: some experiment rows beyond the check (docs/tables/vs_experiments_$fam.md)"
done
(cd tables && sha256sum -- *.csv > SHA256SUMS)
/usr/bin/python3 scripts/pictures.py draw --build "$build" g_vs_st g_vs_chi_by_st
echo "done: $families (tables/dem_<family>.v2.csv); reports in docs/tables/"
