#!/bin/sh
# The Table I collections with Coulomb friction mu between grains: each paper-size case of
# precompute/cases/ released from the lowest 200 mm (as the theta = 45 deg replicas), one run each,
# resumable (rerun the same command). Results: OUT/t1_NAME_muMU.result.json (+ .trace.tsv: g(t)).
# usage: bench/friction_table1.sh BUILD_DIR OUT_DIR MU NAME...   (NAME: dendrite45, globular08, ...)
set -eu
build=$1 out=$2 mu=$3; shift 3
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
for name in "$@"; do
  case_file="$out/t1_${name}_mu${mu}.case"
  { grep -v '^#' "$here/precompute/cases/table1_$name.case"
    echo "fill_height_m = 0.2"
    echo "max_overlap_fraction = 0.35"
    echo "vtk = false"
    echo "trace_every_s = 0.1"
    echo "friction = $mu"; } > "$case_file"
  "$build/precompute/gp_dem" run "$case_file"
done
