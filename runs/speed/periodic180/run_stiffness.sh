#!/bin/sh
# Contact stiffness kn d/W' = 1250 (a quarter of 5000) beside d45g_ff32_s1, K = 32, sleeping
# protocol, one thread on core 1 (only seed 1 was run: the study moved to the no-sleep protocol,
# runs/speed/nosleep180/). Run from the repository root.
cd runs/speed/periodic180 || exit 1
c=d45g_ff32_k1250_s1
[ -f $c.result.json ] && exit 0
OMP_NUM_THREADS=1 taskset -c 1 /usr/bin/time -v ../../../build/precompute/gp_dem run $c.case --out $c 2> $c.time.txt
