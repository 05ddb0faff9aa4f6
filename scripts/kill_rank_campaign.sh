#!/bin/sh
# Campaign of docs/reliability.md: a sweep under `mpirun -np 2` with one rank killed (SIGKILL) at
# a random moment, KILLS times, resumed each time; then its results and table must equal those
# of the same sweep run without a kill (g, steps and simulated time of every job; the table rows).
#   scripts/kill_rank_campaign.sh [KILLS] [WORK_DIR]      (default 10, /tmp/kill_rank_campaign)
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
kills=${1:-10}
work=${2:-/tmp/kill_rank_campaign}
sweep=$src/build/precompute/gp_sweep
rm -rf "$work" && mkdir -p "$work/clean" "$work/killed"
for d in clean killed; do
  printf 'shape = sphere\nn_grains = 60\nd_env_m = 0.007\ndensity_kg_m3 = 1400\ndomain_m = 0.035 0.035 0.1\nmax_time_s = 2\nvtk = false\ncheckpoint_wall_s = 0.2\ntrace_every_s = 0.05\nomega_d = 0.5 4.5 0.5 4.5 0.5 2\n' > "$work/$d/base.case"
  printf 'base = base.case\nout_dir = out\ntable = t.v2.csv\nfamily = globular\nreplicas = 8\nvary = name=ball shape=sphere\nvary = name=glob shape=globular xi=0.6\nst_node = name=air5 fluid=groups stokes_number=1e5 density_ratio=8e-4 drag_time_s=0\nst_node = name=air4 fluid=groups stokes_number=1e4 density_ratio=8e-4 drag_time_s=0\n' > "$work/$d/s.sweep"
done
mpi="mpirun --allow-run-as-root --oversubscribe -np 2 -x OMP_NUM_THREADS=1"
start=$(date +%s)
(cd "$work/clean" && $mpi "$sweep" run s.sweep > run.log 2>&1)
clean_s=$(( $(date +%s) - start ))
echo "uninterrupted: $clean_s s"
done_kills=0 tries=0
while [ "$done_kills" -lt "$kills" ]; do
  tries=$((tries + 1))
  [ "$tries" -gt $((kills * 5)) ] && { echo "only $done_kills kills in $tries tries"; exit 1; }
  (cd "$work/killed" && $mpi "$sweep" run s.sweep >> run.log 2>&1) &
  # a random moment in the first 3 s of each try, so that the sweep outlives the kills
  sleep "$(awk -v s="$clean_s" -v r="$(od -An -N2 -tu2 /dev/urandom)" 'BEGIN { printf "%.2f", 0.5 + 2.5 * r / 65535 }')"
  pids=$(pgrep -f "gp_sweep run s.sweep" -P "$(pgrep -n -f "mpirun.*gp_sweep" || echo 1)" || true)
  victim=$(echo "$pids" | awk 'NF' | shuf -n 1 || true)
  if [ -n "$victim" ] && kill -9 "$victim" 2> /dev/null; then
    done_kills=$((done_kills + 1))
    echo "kill $done_kills: rank pid $victim at $(date +%T)"
  fi
  wait || true
  [ -f "$work/killed/t.v2.csv" ] && [ "$done_kills" -lt "$kills" ] && { echo "the sweep ended after $done_kills kills: make it longer"; exit 1; }
done
(cd "$work/killed" && $mpi "$sweep" run s.sweep >> run.log 2>&1)
status=0
for r in "$work"/clean/out/*.result.json; do
  b="$work/killed/out/$(basename "$r")"
  /usr/bin/python3 - "$r" "$b" <<'PY' || status=1
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
key = lambda r: (r["g_omega"], r["run"]["steps"], r["run"]["sim_time_s"])
if key(a) != key(b):
    print(f"{sys.argv[2]}: {key(b)} against {key(a)} uninterrupted"); sys.exit(1)
PY
done
grep -v '^#' "$work/clean/t.v2.csv" > "$work/clean.rows"
grep -v '^#' "$work/killed/t.v2.csv" > "$work/killed.rows"
cmp "$work/clean.rows" "$work/killed.rows" || { echo "the tables' rows differ"; status=1; }
resumed=$(grep -c '"resumed": true' "$work"/killed/out/*.result.json | awk -F: '{ s += $2 } END { print s }')
echo "kill_rank_campaign: $done_kills kills of a rank, $(ls "$work"/killed/out/*.result.json | wc -l) jobs, $resumed resumed from a checkpoint; results and table $( [ $status = 0 ] && echo identical || echo DIFFER)"
exit $status
