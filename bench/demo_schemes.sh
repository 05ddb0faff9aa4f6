#!/bin/sh
# Wall time against L1 error of the demo column's two schemes on the exact batch-settling
# solutions (docs/benchmarks.md §3): m = 1, 2 and 3.5, cell counts 50..1600, best of 3 runs.
#   bench/demo_schemes.sh [BUILD_DIR] > table.tsv
set -eu
B=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'm\tscheme\tcells\tl1_error\twall_s\tsteps\n'
for m in 1 2 3.5; do
  case $m in 1) base=demo_solver/cases/verify_kynch.case; t_end=40 ;; 2) base=demo_solver/cases/verify_m2.case; t_end=60 ;;
    3.5) base=demo_solver/cases/verify_m2.case; t_end=100 ;; esac
  for scheme in godunov muscl; do
    sed "s/^hindered_exponent.*/hindered_exponent = $m/; s/^t_end_s.*/t_end_s = $t_end/; s/^output_times_s.*/output_times_s = $t_end/" "$base" > "$tmp/c.case"
    echo "scheme = $scheme" >> "$tmp/c.case"
    for r in 1 2 3; do "$B/demo_solver/mushy1d" verify "$tmp/c.case" --cells 50,100,200,400,800,1600 --out "$tmp/v" --replace | awk 'NR > 2 && $1 ~ /^[0-9]+$/' > "$tmp/r$r"; done
    paste "$tmp/r1" "$tmp/r2" "$tmp/r3" | awk -v m=$m -v s=$scheme '{w = $4; if ($11 < w) w = $11; if ($18 < w) w = $18;
      printf "%s\t%s\t%d\t%.4e\t%.4f\t%d\n", m, s, $1, $2, w, $5}'
  done
done
