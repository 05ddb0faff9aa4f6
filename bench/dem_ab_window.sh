#!/bin/sh
# Two gp_dem binaries timed in the same minutes: each resumed from one saved state on one thread,
# A on core 0 and B on core 1, then with the cores swapped; steps a second over the window after
# the progress line at 25 s (past the set-up). On a VM whose speed drifts by tens of per cent
# between runs, this is the comparison that holds.
#   bench/dem_ab_window.sh GP_DEM_A GP_DEM_B CASE CKPT [WINDOW_S]
set -e
a=$(readlink -f "$1"); b=$(readlink -f "$2"); case_file=$(readlink -f "$3"); ckpt=$(readlink -f "$4"); window=${5:-60}
tmp=$(mktemp -d)
cd "$tmp"
cp "$case_file" run.case
rate() {
  awk -F'[][ =]+' '/t_sim/{for(i=1;i<=NF;i++) if($i=="step") s=$(i+1); print $2, s}' "$1" | awk '$1 >= 25' |
    sed -n '1p;$p' | tr '\n' ' ' | awk '{printf "%.0f", ($4-$2)/($3-$1)}'
}
for round in 1 2; do
  if [ $round = 1 ]; then ca=0; cb=1; else ca=1; cb=0; fi
  cp "$ckpt" ra.ckpt
  cp "$ckpt" rb.ckpt
  OMP_NUM_THREADS=1 taskset -c $ca timeout -s KILL "$window" "$a" run run.case --out ra 2> la.txt &
  OMP_NUM_THREADS=1 taskset -c $cb timeout -s KILL "$window" "$b" run run.case --out rb 2> lb.txt || true
  wait || true
  echo "round $round: A (core $ca) $(rate la.txt) steps/s, B (core $cb) $(rate lb.txt) steps/s"
done
rm -rf "$tmp"
