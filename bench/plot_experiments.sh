#!/bin/sh
# The liquid model's packing fractions against St beside the paper's experiments (Fig. 9 numbers
# of Sec. V B), from docs/validation/experiments.csv.
# usage: bench/plot_experiments.sh [CSV] OUT.png
set -eu
if [ $# -eq 2 ]; then csv=$1; out=$2; else csv=docs/validation/experiments.csv; out=$1; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for shape in sphere dendrite45; do
  awk -F, -v s=$shape 'NR > 1 && $1 == s && $4 != "" {print $3, $4, $5}' "$csv" > "$tmp/dem_$shape.dat"
  awk -F, -v s=$shape 'NR > 1 && $1 == s && $7 != "" && $3 != "" {print $3, $7, $8}' "$csv" > "$tmp/exp_$shape.dat"
done
gnuplot <<GP
set terminal pngcairo size 1000,650 font ",11" noenhanced
set output "$out"
set logscale x
set format x "1e%L"
set xlabel "St (Eq. 9 on Table III; Eq. A2 in air)"
set ylabel "packing fraction"
set grid
set key bottom right
set yrange [0.35:0.7]
set xrange [5e-4:1e6]
plot "$tmp/dem_sphere.dat" using 1:2:3 with yerrorlines pt 7 lc rgb "#1b9e77" title "DEM, spheres (fitted: glycerol, air)", \
     "$tmp/exp_sphere.dat" using 1:2:3 with yerrorbars pt 6 ps 2 lc rgb "#1b9e77" title "experiment, spheres", \
     "$tmp/dem_dendrite45.dat" using 1:2:3 with yerrorlines pt 9 lc rgb "#3355cc" title "DEM, theta 45 dendrites (predicted)", \
     "$tmp/exp_dendrite45.dat" using 1:2:3 with yerrorbars pt 8 ps 2 lc rgb "#3355cc" title "experiment, theta 45 dendrites"
GP
