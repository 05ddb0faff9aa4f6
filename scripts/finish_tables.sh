#!/bin/sh
# Turns the finished table sweeps into the shipped family tables and their checks, in one go:
#   scripts/finish_tables.sh [BUILD_DIR [FAMILY...]]   (default build/, both families)
# A family whose sweep is finished can be done alone (scripts/finish_tables.sh build globular).
# For each family: gp_sweep table (refuses while a job is to do or a node lacks a counted run),
# grainpack table validate and loo, the comparison with docs/validation/experiments.csv at the
# experiments' St (scripts/table_vs_experiments.py), then tables/SHA256SUMS anew and the pictures.
# Reconfigure and rebuild afterwards: the tables are then compiled in and the dendritic one is the
# library's default (tables/README.md).
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
families=${*:-dendritic globular}
mkdir -p docs/tables
for fam in $families; do
  case $fam in dendritic|globular) ;; *) echo "finish_tables.sh: family must be dendritic or globular, got '$fam'" >&2; exit 2 ;; esac
  sweep=precompute/sweeps/tables_$fam.sweep
  table=tables/dem_$fam.v2.csv
  "$build/precompute/gp_sweep" table "$sweep"
  "$build/tools/grainpack" table validate "$table"
  "$build/tools/grainpack" table loo "$table" > docs/tables/loo_$fam.md
  /usr/bin/python3 scripts/table_vs_experiments.py "$table" docs/validation/experiments.csv "$build/tools/grainpack" \
    > docs/tables/vs_experiments_$fam.md || echo "$table: some experiment rows outside the scatter (docs/tables/vs_experiments_$fam.md)"
done
(cd tables && sha256sum -- *.csv > SHA256SUMS)
/usr/bin/python3 scripts/plot_table_sweep.py
echo "done: $families (tables/dem_<family>.v2.csv); reports in docs/tables/"
