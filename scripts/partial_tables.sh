#!/bin/sh
# Reports on the table sweeps while they run: for each family, a partial table of the nodes that
# every shape has finished (gp_sweep table --partial; not a table to ship), its leave-one-out and
# its comparison with docs/validation/experiments.csv, written to docs/tables/partial_*.md.
#   scripts/partial_tables.sh [BUILD_DIR [FAMILY...]]      (default build/, both families)
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
families=${*:-dendritic globular}
mkdir -p docs/tables
tmp=$(mktemp -d)
for fam in $families; do
  case $fam in dendritic|globular) ;; *) echo "partial_tables.sh: family must be dendritic or globular, got '$fam'" >&2; exit 2 ;; esac
  sweep=precompute/sweeps/tables_$fam.sweep
  part=$tmp/${fam}_partial.csv
  "$build/precompute/gp_sweep" table "$sweep" --partial "$part" > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
  "$build/tools/grainpack" table validate "$part" > /dev/null
  nodes=$(grep '^# partial:' "$part" | sed 's/^# partial: yes: //; s/, the runs finished.*//')
  {
    echo "# Partial $fam table ($(date -u +%Y-%m-%d)): leave-one-out"
    echo
    echo "\`scripts/partial_tables.sh\`: the nodes finished for every shape ($nodes). Not a shipped table."
    echo
    "$build/tools/grainpack" table loo "$part"
  } > docs/tables/partial_loo_$fam.md
  {
    echo "# Partial $fam table against the experiment cases ($(date -u +%Y-%m-%d))"
    echo
    echo "\`scripts/partial_tables.sh\` ($nodes)."
    echo
    /usr/bin/python3 scripts/table_vs_experiments.py "$part" docs/validation/experiments.csv "$build/tools/grainpack" | sed "s#$part#the partial table#" || true
  } > docs/tables/partial_vs_experiments_$fam.md
done
rm -rf "$tmp"
echo "$families: docs/tables/partial_loo_<family>.md, docs/tables/partial_vs_experiments_<family>.md"
