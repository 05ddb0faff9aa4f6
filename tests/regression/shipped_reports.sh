#!/bin/sh
# The shipped reports are what the scripts make from the committed data: the experiment rows
# (scripts/experiments_csv.py over runs/), and per family the comparison with them
# (scripts/table_vs_experiments.py) and the leave-one-out report (grainpack table loo), as
# scripts/finish_tables.sh writes them. A report edited by hand, or left behind by a change of
# its data or of its script, fails here naming the file.
#   shipped_reports.sh SOURCE_DIR GP_DEM GRAINPACK WORK_DIR
set -u
src=$1 gp_dem=$2 grainpack=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cd "$src"
stale=0
check() {  # check [--any-status] FILE COMMAND...: COMMAND's output must be FILE byte for byte
  any=no
  [ "$1" = --any-status ] && { any=yes; shift; }
  file=$1; shift
  if ! "$@" > "$work/out" 2> "$work/err" && [ $any = no ]; then
    echo "FAIL: $file: the command that makes it failed: $*: $(tail -3 "$work/err")"; stale=1; return
  fi
  if ! cmp -s "$work/out" "$file"; then
    echo "FAIL: $file is not what '$*' makes from the committed data:"; diff "$file" "$work/out" | head -10; stale=1
  else
    echo "ok: $file"
  fi
}
export GP_DEM="$gp_dem"
check docs/validation/experiments.csv /usr/bin/python3 scripts/experiments_csv.py
for fam in dendritic globular; do
  # (exits 1 when a row lies beyond 2 combined sd or the rows fail chi^2: the report says which; finish_tables.sh goes on)
  check --any-status docs/tables/vs_experiments_$fam.md /usr/bin/python3 scripts/table_vs_experiments.py tables/dem_$fam.v2.csv docs/validation/experiments.csv "$grainpack"
  check docs/tables/loo_$fam.md "$grainpack" table loo tables/dem_$fam.v2.csv
  # a rebuilt table against the v2 table it replaced (kept beside the v2 runs)
  [ -f docs/tables/v3_vs_v2_$fam.md ] && check --any-status docs/tables/v3_vs_v2_$fam.md /usr/bin/python3 scripts/compare_tables.py \
    tables/dem_$fam.v2.csv runs/tables_bulk/dem_$fam.v2.csv "$grainpack"
done
exit $stale
