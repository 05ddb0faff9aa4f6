#!/bin/sh
# Our DEM packing fractions in Omega against chi, beside Eq. (11) of the paper.
# usage: bench/plot_g_vs_chi.sh OUT.png RESULT.json...   (labels come from the result files)
# Runs are grouped by their contact model: frictionless with inscribed spheres (the paper's),
# sphere_inset < 1, friction > 0; each group is one series.
set -eu
out=$1; shift
here=$(realpath "$(dirname "$0")")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -v '^#' "$here/../tables/eq11_correlation.v1.csv" | tail -n +2 | tr ',' ' ' > "$tmp/eq11.dat"
/usr/bin/python3 - "$tmp" "$@" <<'PY'
import json, sys
tmp, paths = sys.argv[1], sys.argv[2:]
groups = {}
for path in paths:
    r = json.load(open(path)); i = r["inputs"]
    shape = i.get("shape", "?")
    label = {"dendrite": f"theta {i.get('theta_deg', '')}", "globular": f"xi {i.get('xi', '')}"}.get(shape, shape)
    inset, mu = float(i.get("sphere_inset", 1)), float(i.get("friction", 0))
    key = ("frictionless, inscribed contact spheres (the paper's model)" if inset == 1 and mu == 0 else
           f"frictionless, sphere centres {inset:g} radius below the surface (sphere_inset = {inset:g})" if mu == 0 else
           f"friction mu = {mu:g}")
    groups.setdefault(key, []).append(f"{r['chi']:.5f} {r['g_omega']:.5f} {r['g_omega_bootstrap_se']:.5f} \"{label}\"\n")
with open(f"{tmp}/series.gp", "w") as gp:
    for k, (name, rows) in enumerate(sorted(groups.items())):
        open(f"{tmp}/dem{k}.dat", "w").writelines(rows)
        gp.write(f', "{tmp}/dem{k}.dat" using 1:2:3 with yerrorbars pt {7 + 2 * k} title "{name}"')
        gp.write(f', "{tmp}/dem{k}.dat" using 1:2:4 with labels noenhanced offset 1,0.6 left font ",8" notitle')
PY
series=$(cat "$tmp/series.gp")
gnuplot <<GP
set terminal pngcairo size 1000,650 font ",11" noenhanced
set output "$out"
set xlabel "chi = d_env / l_env"
set ylabel "g in Omega (bootstrap se)"
set grid
set key bottom right
set yrange [0.3:0.75]
plot "$tmp/eq11.dat" using 1:3 with lines lw 2 title "Eq. (11) of the paper (its DEM fit)" $series
GP
