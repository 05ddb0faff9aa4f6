#!/bin/sh
# Contact stiffness against g and run time in the no-sleep protocol of the predictions
# (docs/validation.md §14): kn d/W' = 5000 (the calibrated value) and 1250, K = 32, seeds 1–6 (SEEDS="..." for fewer).
# One stream per core: run.sh 5000 0 & run.sh 1250 1 &   (from the repository root)
k=$1; core=$2
cd runs/speed/nosleep180 || exit 1
for s in ${SEEDS:-1 2 3 4 5 6}; do
  c=ff32_k${k}_s$s
  [ -f $c.result.json ] && continue
  OMP_NUM_THREADS=1 taskset -c $core /usr/bin/time -v ../../../build/precompute/gp_dem run $c.case --out $c 2> $c.time.txt
done
