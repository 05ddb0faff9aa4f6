#!/bin/sh
# Density scaling on the sphere glycerol calibration case (runs/nosleep/sphere_glycerol_s?):
# one thread a run, one core. run.sh CORE CASE... (names without .case; from the repository root)
core=$1; shift
cd runs/speed/sphere_ms || exit 1
for c in "$@"; do
  [ -f $c.result.json ] && continue
  OMP_NUM_THREADS=1 taskset -c $core /usr/bin/time -v ../../../build/precompute/gp_dem run $c.case --out $c 2> $c.time.txt
done
