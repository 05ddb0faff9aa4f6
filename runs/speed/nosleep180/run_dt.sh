#!/bin/sh
# The time step and the dashpots' integration against g and run time in the no-sleep protocol:
# dt_fraction 0.025, 0.07 and 0.10 beside the default 0.05 (ff32_k5000_s?), and implicit dashpots
# at 0.05-0.20 (imp_dt*_s?), K = 32, kn d/W' = 5000, one thread a run. run_dt.sh CORE CASE...
# (names without .case; from the repository root). RUN_DIR: another folder of runs/speed/.
core=$1; shift
cd ${RUN_DIR:-runs/speed/nosleep180} || exit 1
for c in "$@"; do
  [ -f $c.result.json ] && continue
  OMP_NUM_THREADS=1 taskset -c $core /usr/bin/time -v ../../../build/precompute/gp_dem run $c.case --out $c 2> $c.time.txt
done
