#!/bin/sh
# Runs gp_dem cases one after another on one thread, skipping those with a result; a killed run
# resumes from its checkpoint when the queue is started again.
#   scripts/run_queue.sh CASE...    (log beside each case: PREFIX.log)
set -u
B=${GP_DEM:-build/precompute/gp_dem}
for c in "$@"; do
  p=${c%.case}
  [ -f "$p.result.json" ] && continue
  OMP_NUM_THREADS=1 "$B" run "$c" >> "$p.log" 2>&1 || echo "$c: failed (see $p.log)" >&2
done
