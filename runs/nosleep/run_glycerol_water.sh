#!/bin/sh
# The glycerol-water experiment cases without sleeping (St 0.81 spheres, 2.1 dendrites), finished ones skipped.
cd "$(dirname "$0")"
for c in sphere_glycerol_water_s1.case sphere_glycerol_water_s2.case sphere_glycerol_water_s3.case \
         dendrite45_glycerol_water_s1.case dendrite45_glycerol_water_s2.case dendrite45_glycerol_water_s3.case; do
  p=${c%.case}; [ -f $p.result.json ] && continue
  OMP_NUM_THREADS=1 ${GP_DEM:-../../build/precompute/gp_dem} run $c --out $p > $p.log 2>&1
done
