#!/bin/sh
# 1000 calibrated θ = 45° dendrites in glycerol, the tables' periodic scene, the no-sleep protocol
# of the predictions, K = 32, two threads on the otherwise idle 2-core VM. run_nosleep.sh CASE...
# (names without .case; from the repository root)
cd runs/speed/periodic1000 || exit 1
for c in "$@"; do
  [ -f $c.result.json ] && continue
  OMP_NUM_THREADS=2 /usr/bin/time -v ../../../build/precompute/gp_dem run $c.case --out $c 2> $c.time.txt
done
