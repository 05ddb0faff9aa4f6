#!/bin/sh
# L1 error against wall time of the demo's two schemes (docs/benchmarks.md §3), from the table
# of bench/demo_schemes.sh:  bench/plot_demo_schemes.sh TABLE.tsv OUT.png
set -eu
tsv=$1 out=$2
gnuplot <<EOT
set terminal pngcairo size 900,600 noenhanced
set output '$out'
set logscale xy
set grid
set key top right
set xlabel 'wall time (s), best of 3'
set ylabel 'L1 error against the exact solution'
set title 'mushy1d batch settling: first-order Godunov vs MUSCL (MC limiter), SSP-RK3, 50-1600 cells'
plot for [m in "1 2 3.5"] '$tsv' using (stringcolumn(1) eq m && stringcolumn(2) eq "godunov" ? \$5 : 1/0):(\$4) \
       with linespoints lw 2 dt 2 pt 5 title sprintf('m = %s, godunov', m), \
     for [m in "1 2 3.5"] '$tsv' using (stringcolumn(1) eq m && stringcolumn(2) eq "muscl" ? \$5 : 1/0):(\$4) \
       with linespoints lw 2 dt 1 pt 7 title sprintf('m = %s, muscl', m)
EOT
