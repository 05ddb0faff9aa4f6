#!/bin/sh
# The table jobs at St <= 1 without sleeping, one after another (finished ones skipped).
cd "$(dirname "$0")"
for c in sphere_st1e0_s2.case sphere_st1e0_s3.case globular06_st1e0_s2.case globular06_st1e0_s3.case; do
  p=${c%.case}; [ -f $p.result.json ] && continue
  OMP_NUM_THREADS=1 ${GP_DEM:-../../build/precompute/gp_dem} run $c --out $p > $p.log 2>&1
done
