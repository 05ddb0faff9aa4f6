#!/bin/sh
# Steps a second of gp_dem over a fixed wall window, resumed from one saved state, on 1 and on 2
# threads (or THREADS="..."): the threads' speed-up on a bed, without the minutes before it.
#   bench/dem_threads_window.sh GP_DEM CASE CKPT [WINDOW_S]
# CASE and CKPT must belong together (the checkpoint's case hash). The rate is taken between the
# progress lines at 25 s (past the set-up) and the last one; the copies live in a temporary folder.
set -e
bin=$(readlink -f "$1"); case_file=$(readlink -f "$2"); ckpt=$(readlink -f "$3"); window=${4:-60}
tmp=$(mktemp -d)
cd "$tmp"
cp "$case_file" run.case
for th in ${THREADS:-1 2}; do
  cp "$ckpt" r$th.ckpt
  OMP_NUM_THREADS=$th timeout -s KILL "$window" "$bin" run run.case --out r$th 2> l$th.txt || true
  awk -F'[][ =]+' '/t_sim/{for(i=1;i<=NF;i++) if($i=="step") s=$(i+1); print $2, s}' l$th.txt | awk '$1 >= 25' |
    sed -n '1p;$p' | tr '\n' ' ' | awk -v th=$th '{printf "threads %s: %.0f steps/s (%d steps in %d s)\n", th, ($4-$2)/($3-$1), $4-$2, $3-$1}'
done
rm -rf "$tmp"
