#!/bin/sh
# The DEM's numerics, cost against error, on the committed replica groups of one case: the
# no-sleep glycerol theta = 45 deg dendrites, 180 grains x 1002 spheres in the tables' periodic
# scene (runs/speed/nosleep180/, docs/benchmarks.md §5). Draws OUT.png; --markdown prints the table.
#   bench/dem_tradeoff.sh OUT.png [--markdown]
set -eu
here=$(dirname "$0")
d=${RUNS:-$here/../runs/speed/nosleep180}
exec /usr/bin/python3 "$here/plot_dem_tradeoff.py" ${2:-} "$1" \
  "implicit 0.14 t_c=$d/imp_dt14_s*.result.json" \
  "implicit 0.05=$d/imp_dt05_s?.result.json" \
  "implicit 0.10=$d/imp_dt10_s?.result.json" \
  "implicit 0.20=$d/imp_dt20_s?.result.json" \
  "explicit 0.025=$d/ff32_k5000_dt025_s?.result.json" \
  "explicit 0.05=$d/ff32_k5000_s?.result.json" \
  "explicit 0.07=$d/ff32_k5000_dt07_s?.result.json" \
  "explicit, kn 1250 W/d=$d/ff32_k1250_s?.result.json" \
  "implicit 0.14, release 0.18=$d/rel18_s?.result.json" \
  "s = 10, K = 32=$d/ms10_s*.result.json" \
  "s = 10, K = 10=$d/ms10k10_s*.result.json" \
  "s = 100, K = 32=$d/ms100_s*.result.json" \
  "s = 100, K = 3=$d/ms100k3_s*.result.json"
