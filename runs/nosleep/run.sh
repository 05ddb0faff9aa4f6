#!/bin/sh
# Runs this folder's cases one after another (finished ones are skipped, killed ones resume).
cd "$(dirname "$0")"
for c in dendrite45_st1e1_s1.case sphere_glycerol_s1.case dendrite45_glycerol_s1.case; do
  p=${c%.case}; [ -f $p.result.json ] && continue
  OMP_NUM_THREADS=1 ${GP_DEM:-../../build/precompute/gp_dem} run $c --out $p > $p.log 2>&1
done
