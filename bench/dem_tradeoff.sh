#!/bin/sh
# DEM run time against packing fraction: one parameter varied at a time around a base case of
# 300 theta = 45 deg dendrites (precompute/sweeps/low_st_base.case with 300 grains).
# usage: bench/dem_tradeoff.sh BUILD_DIR WORK_DIR > table.md
# Also writes WORK_DIR/tradeoff.dat and, with gnuplot, WORK_DIR/tradeoff.png (g against wall time).
# (SPHERES, DTS, DRAGS, KNS, NGRAINS, FILLS, SEEDS, SKINS, FRICTIONS narrow the lists, NOSLEEP= skips the no-sleep
#  run, NOTENSION= the run without dashpot tension;
#  KEEP=1 reuses finished results in WORK_DIR)
set -eu
build=$(realpath "$1"); work=$2; here=$(realpath "$(dirname "$0")")
mkdir -p "$work"
base="$here/../precompute/sweeps/low_st_base.case"
run() {  # name, extra key=value lines
  name=$1; shift
  drop="-e ^max_time_s"
  ng="n_grains = 300"
  for kv in "$@"; do drop="$drop -e ^${kv%% *}"; case $kv in n_grains*) ng=;; esac; done
  # shellcheck disable=SC2086
  { grep -v -e ^n_grains $drop "$base"; [ -n "$ng" ] && echo "$ng"; echo "max_time_s = 20"; echo "vtk = false"; for kv in "$@"; do echo "$kv"; done; } > "$work/$name.case"
  if [ -f "$work/$name.result.json" ] && [ -n "${KEEP:-}" ]; then :; else rm -f "$work/$name.result.json" "$work/$name.ckpt"; fi
  "$build/precompute/gp_dem" run "$work/$name.case" --out "$work/$name" 2> "$work/$name.log" || { echo "| $name | failed: $(tail -n 1 "$work/$name.log") | | | | | |"; return; }
  /usr/bin/python3 - "$work/$name.result.json" "$name" "$*" "$work/tradeoff.dat" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); run = r["run"]
print(f"| {sys.argv[2]} | {sys.argv[3] or 'base'} | {r['g_omega']:.4f} ± {r['g_omega_bootstrap_se']:.4f} | {r['n_cells_omega']} | {run['wall_time_s']:.1f} | {run['steps']} | {r['status']} |")
with open(sys.argv[4], "a") as dat:
    dat.write(f"{sys.argv[2]} {run['wall_time_s']:.2f} {r['g_omega']:.5f} {r['g_omega_bootstrap_se']:.5f} {r['status']}\n")
PY
}
rm -f "$work/tradeoff.dat"
echo "| run | change from base | g_Ω ± bootstrap se | cells in Ω | wall (s) | steps | status |"
echo "|---|---|---|---|---|---|---|"
run base
for n in ${SPHERES-100 250 1000}; do run "spheres_$n" "n_spheres = $n"; done
for f in ${DTS-0.025 0.1 0.2}; do run "dt_$f" "dt_fraction = $f"; done
for t in ${DRAGS-0.005 0.02}; do run "drag_$t" "drag_time_s = $t"; done
for k in ${KNS-5000 10000}; do run "kn_$k" "kn_n_m = $k"; done
# More grains in a taller column (same Omega, 1.5-3.5 d above the floor).
for n in ${NGRAINS-600}; do run "grains_$n" "n_grains = $n" "domain_m = 0.056 0.056 0.32" "fill_height_m = 0.3"; done
for f in ${FILLS-0.1}; do run "fill_$f" "fill_height_m = $f"; done
if [ -n "${NOTENSION-1}" ]; then run notension "dashpot_tension = false"; fi
if [ -n "${NOSLEEP-1}" ]; then run nosleep "sleep = false"; fi
for s in ${SEEDS-2 3}; do run "seed_$s" "seed = $s"; done
# Speed only: the list skin leaves the trajectory bit for bit unchanged.
for k in ${SKINS-0.5 1.5 2}; do run "skin_$k" "list_skin = $k"; done
for m in ${FRICTIONS-0.5}; do run "friction_$m" "friction = $m"; done
if command -v gnuplot > /dev/null && [ -s "$work/tradeoff.dat" ]; then
  gnuplot -e "dat='$work/tradeoff.dat'; out='$work/tradeoff.png'" "$here/tradeoff_plot.gp"
fi
