#!/bin/sh
# Kills the real binaries with SIGKILL at several moments and resumes them; the results must equal
# an uninterrupted run's (g, steps, trace), and no file may be left half-written.
#   kill9.sh GP_DEM GP_SWEEP WORK_DIR
set -eu
dem=$1 sweep=$2 work=$3
rm -rf "$work" && mkdir -p "$work/a" "$work/b" "$work/sa" "$work/sb"
cat > "$work/case" <<EOT
shape = sphere
n_grains = 150
d_env_m = 0.007
density_kg_m3 = 1400
domain_m = 0.05 0.05 0.15
max_time_s = 0.6
vtk = false
checkpoint_wall_s = 0.05
trace_every_s = 0.05
omega_d = 0.5 6.5 0.5 6.5 0.5 2
EOT
cp "$work/case" "$work/a/k.case"
cp "$work/case" "$work/b/k.case"
OMP_NUM_THREADS=1 "$dem" run "$work/a/k.case" 2> /dev/null
# The same case killed after 0.4 s of wall time, then after a tenth of a second longer each time
# (so that a loaded machine still gets past its checkpoints), until it finishes by itself.
kills=0 tries=0
while [ ! -f "$work/b/k.result.json" ]; do
  OMP_NUM_THREADS=1 "$dem" run "$work/b/k.case" 2> /dev/null &
  pid=$!
  sleep "$(awk -v k=$tries 'BEGIN { print 0.4 + 0.1 * k }')"
  if kill -9 "$pid" 2> /dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2> /dev/null || true
  tries=$((tries + 1))
  [ "$tries" -gt 60 ] && { echo "did not finish after $kills kills"; exit 1; }
done
field() { sed -n "s/.*\"$2\": \\([-0-9.e+]*\\).*/\\1/p" "$1" | head -1; }
for f in g_omega steps sim_time_s; do
  x=$(field "$work/a/k.result.json" $f) y=$(field "$work/b/k.result.json" $f)
  [ "$x" = "$y" ] || { echo "$f differs after $kills kills: $x uninterrupted, $y resumed"; exit 1; }
done
cmp "$work/a/k.trace.tsv" "$work/b/k.trace.tsv" || { echo "traces differ after $kills kills"; exit 1; }
[ "$kills" -ge 1 ] || { echo "the run ended before any kill: make it longer"; exit 1; }
# A small sweep, killed likewise, ends with every job's result equal to an uninterrupted sweep's.
for d in sa sb; do
  cp "$work/case" "$work/$d/base.case"
  printf 'base = base.case\nout_dir = out\nreplicas = 2\nvary = shape=sphere n_grains=120\n' > "$work/$d/s.sweep"
done
OMP_NUM_THREADS=1 "$sweep" run "$work/sa/s.sweep" 2> /dev/null
skills=0
until OMP_NUM_THREADS=1 timeout -s KILL "$(awk -v k=$skills 'BEGIN { print 1.2 + 0.2 * k }')" "$sweep" run "$work/sb/s.sweep" 2> /dev/null; do
  skills=$((skills + 1))
  [ "$skills" -gt 60 ] && { echo "sweep did not finish after 60 kills"; exit 1; }
done
for r in "$work"/sa/out/*.result.json; do
  b="$work/sb/out/$(basename "$r")"
  [ "$(field "$r" g_omega)" = "$(field "$b" g_omega)" ] || { echo "$(basename "$r") differs after $skills sweep kills"; exit 1; }
done
# Nothing half-written: every result and checkpoint left parses (results are whole JSON).
for r in "$work"/b/*.json "$work"/sb/out/*.json; do tail -c 2 "$r" | grep -q '}' || { echo "$r is cut short"; exit 1; }; done
echo "kill -9: gp_dem killed $kills times, gp_sweep $skills times; results identical"
