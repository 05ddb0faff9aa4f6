#!/bin/sh
# Runs the two table sweeps to the end on two cores: two processes, each going node by node from
# the cheapest (St = 1, 0.1, 0.01, then 1e-3; the St >= 10 nodes are done) through both families,
# sharing the jobs through gp_sweep's per-job locks (each job computed once, the spheres shared by
# both families included), resuming whatever a killed run left (checkpoints). gp_sweep writes each
# table when its sweep is complete.
#   scripts/run_table_sweeps.sh [BUILD_DIR]      (default build; logs runs/tables_bulk/worker*.log)
# Then: scripts/finish_tables.sh (reports, checksums, pictures).
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}/precompute/gp_sweep
[ -x "$B" ] || { echo "run_table_sweeps.sh: $B not found: build first (README.md)" >&2; exit 1; }
# A copy, so that rebuilding the tree does not change the binary under a running sweep.
bin=$(mktemp /tmp/gp_sweep.XXXXXX)
cp "$B" "$bin"
chmod 755 "$bin"
worker() {
  for n in st1e0 st1e-1 st1e-2 st1e-3 st3e0 st1e1 st3e1 st1e2 st1e3 st1e4 st1e5 st3e5; do
    OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_globular.sweep --only "_${n}_" || true
    OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_dendritic.sweep --only "_${n}_" || true
  done
  # Whole sweeps once more: each writes its table if complete.
  OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_globular.sweep || true
  OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_dendritic.sweep || true
}
worker > runs/tables_bulk/worker1.log 2>&1 &
worker > runs/tables_bulk/worker2.log 2>&1 &
wait
rm -f "$bin"
