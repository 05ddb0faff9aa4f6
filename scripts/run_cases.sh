#!/bin/sh
# Runs DEM cases one after another: finished ones (a result on disk) are skipped, killed ones
# resume from their checkpoint. The one run script for the folders under runs/.
#   scripts/run_cases.sh [options] FOLDER [NAME...]     NAME: a case without .case (default: every case there)
# options: --threads N (OMP_NUM_THREADS, default 1), --core C (taskset -c C), --time (the
# /usr/bin/time -v log beside the result as NAME.time.txt; otherwise gp_dem's output as NAME.log)
set -eu
threads=1 core= timed=no
while [ $# -gt 0 ]; do
  case $1 in
    --threads) threads=$2; shift 2 ;;
    --core) core=$2; shift 2 ;;
    --time) timed=yes; shift ;;
    -*) echo "run_cases.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "usage: scripts/run_cases.sh [--threads N] [--core C] [--time] FOLDER [NAME...]" >&2; exit 2; }
gp_dem=$(realpath "${GP_DEM:-build/precompute/gp_dem}")
cd "$1"; shift
[ $# -gt 0 ] || set -- $(for c in *.case; do echo "${c%.case}"; done)
for p in "$@"; do
  [ -f "$p.case" ] || { echo "run_cases.sh: no case $p.case in $(pwd)" >&2; exit 2; }
  [ -f "$p.result.json" ] && continue
  pin=""; [ -n "$core" ] && pin="taskset -c $core"
  if [ $timed = yes ]; then
    OMP_NUM_THREADS=$threads $pin /usr/bin/time -v "$gp_dem" run "$p.case" --out "$p" 2> "$p.time.txt"
  else
    OMP_NUM_THREADS=$threads $pin "$gp_dem" run "$p.case" --out "$p" > "$p.log" 2>&1
  fi
done
