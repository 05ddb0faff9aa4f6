#!/bin/sh
# Runs this folder's cases one after another (resumable: finished ones are skipped).
cd "$(dirname "$0")"
for c in sphere_st230_dr085_s*.case sphere_st230_dr072_s*.case sphere_st230_dr072_fill030_s*.case; do
  p=${c%.case}; [ -f $p.result.json ] && continue
  OMP_NUM_THREADS=1 ${GP_DEM:-../../build/precompute/gp_dem} run $c --out $p > $p.log 2>&1
done
