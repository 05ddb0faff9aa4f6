#!/bin/sh
# Two gp_sweep processes started together on one sweep share its jobs through the per-job locks:
# every job is computed exactly once, both processes do some, and the results equal a
# single-process sweep's, bit for bit.
#   sweep_shared.sh GP_SWEEP WORK_DIR
set -eu
sweep=$1 work=$2
rm -rf "$work" && mkdir -p "$work/one" "$work/two"
for d in one two; do
  cat > "$work/$d/base.case" <<EOT
shape = sphere
n_grains = 120
d_env_m = 0.007
density_kg_m3 = 1400
domain_m = 0.05 0.05 0.15
max_time_s = 0.5
vtk = false
trace_every_s = 0.05
omega_d = 0.5 6.5 0.5 6.5 0.5 2
EOT
  printf 'base = base.case\nout_dir = out\nreplicas = 3\nvary = name=a shape=sphere n_grains=120\nvary = name=b shape=sphere n_grains=100\n' > "$work/$d/s.sweep"
done
OMP_NUM_THREADS=1 "$sweep" run "$work/one/s.sweep" 2> "$work/one.log"
OMP_NUM_THREADS=1 "$sweep" run "$work/two/s.sweep" 2> "$work/p1.log" &
p1=$!
OMP_NUM_THREADS=1 "$sweep" run "$work/two/s.sweep" 2> "$work/p2.log" &
p2=$!
wait $p1 || { echo "process 1 failed"; cat "$work/p1.log"; exit 1; }
wait $p2 || { echo "process 2 failed"; cat "$work/p2.log"; exit 1; }
# Lines "[rank 0] NAME: STATUS g = G" are jobs a process computed ("done before" lines are not).
computed() { grep -c ': [a-z_]* g = ' "$1" || true; }
n1=$(computed "$work/p1.log") n2=$(computed "$work/p2.log") jobs=6
[ $((n1 + n2)) -eq $jobs ] || { echo "computed $n1 + $n2 jobs, want $jobs (each exactly once)"; cat "$work/p1.log" "$work/p2.log"; exit 1; }
[ "$n1" -ge 1 ] && [ "$n2" -ge 1 ] || { echo "one process did all the work ($n1, $n2): the jobs were not shared"; exit 1; }
field() { sed -n "s/.*\"$2\": \\([-0-9.e+]*\\).*/\\1/p" "$1" | head -1; }
for r in "$work"/one/out/*.result.json; do
  b="$work/two/out/$(basename "$r")"
  [ -f "$b" ] || { echo "$(basename "$r") missing from the shared sweep"; exit 1; }
  for f in g_omega steps; do
    [ "$(field "$r" $f)" = "$(field "$b" $f)" ] || { echo "$(basename "$r"): $f differs from the single-process sweep"; exit 1; }
  done
done
echo "two processes computed $n1 + $n2 of $jobs jobs, each once; results identical"
