#!/bin/sh
# Runs the two table sweeps to the end on two cores, one process per family, node by node from
# the cheapest (St = 1, 0.1, 0.01, then 1e-3; the St >= 10 nodes are done), resuming whatever a
# killed run left (checkpoints), and writes both tables at the end (gp_sweep does when a sweep
# is complete). The globular process runs the spheres, shared by both families; the dendritic
# one runs only its dendrites, so the two never take the same job.
#   scripts/run_table_sweeps.sh [BUILD_DIR]      (default build; logs in runs/tables_bulk/*.log)
# Then: scripts/finish_tables.sh (reports, checksums, pictures).
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}/precompute/gp_sweep
[ -x "$B" ] || { echo "run_table_sweeps.sh: $B not found: build first (README.md)" >&2; exit 1; }
# A copy, so that rebuilding the tree does not change the binary under a running sweep.
bin=$(mktemp /tmp/gp_sweep.XXXXXX)
cp "$B" "$bin"
nodes="st1e0 st1e-1 st1e-2 st1e-3 st1e1 st1e2 st1e3 st1e4 st1e5 st3e5"
(
  for n in $nodes; do
    OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_globular.sweep --only "_${n}_" || true
  done
) > runs/tables_bulk/globular.log 2>&1 &
(
  for n in $nodes; do
    set --
    for t in 40 45 50 60 75 90; do set -- "$@" --only "dendrite${t}_${n}_"; done
    OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_dendritic.sweep "$@" || true
  done
) > runs/tables_bulk/dendritic.log 2>&1 &
wait
# Both complete: one more pass writes each table (a no-op run when every job is done).
OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_globular.sweep >> runs/tables_bulk/globular.log 2>&1 || true
OMP_NUM_THREADS=1 "$bin" run precompute/sweeps/tables_dendritic.sweep >> runs/tables_bulk/dendritic.log 2>&1 || true
rm -f "$bin"
