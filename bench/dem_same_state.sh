#!/bin/sh
# Whether two gp_dem binaries follow one trajectory: CASE run on each for T simulated seconds
# (max_time_s replaced), THREADS threads each, one after the other; prints the byte offsets at
# which the two final checkpoints differ. Bit-identical runs differ only in the stored wall time
# (bytes 65-72) and the checksum (the last 8 bytes).
#   bench/dem_same_state.sh GP_DEM_A GP_DEM_B CASE [T_S] [THREADS]
set -e
a=$(readlink -f "$1"); b=$(readlink -f "$2"); case_file=$(readlink -f "$3"); t=${4:-12}; th=${5:-2}
tmp=$(mktemp -d)
cd "$tmp"
sed "s/^max_time_s.*/max_time_s = $t/" "$case_file" > run.case
OMP_NUM_THREADS=$th "$a" run run.case --out a 2> la.txt
OMP_NUM_THREADS=$th "$b" run run.case --out b 2> lb.txt
echo "differing bytes: $(cmp -l a.final.ckpt b.final.ckpt | awk '{print $1}' | tr '\n' ' ')(of $(wc -c < a.final.ckpt))"
tail -n 1 la.txt lb.txt
rm -rf "$tmp"
