#!/usr/bin/python3
"""Pictures of the (chi, St) table sweep from its result files, finished nodes only:

usage: scripts/plot_table_sweep.py [RUNS_DIR] [IMG_DIR] [SUFFIX]
  (defaults runs/tables_bulk, docs/img and no suffix; writes g_vs_st$SUFFIX.png and
  g_vs_chi_by_st$SUFFIX.png; the walled cross-check: runs/tables docs/img _walled)

g_vs_st.png: g against St for each shape of the sweep, the mean over the finished seeds with
their standard deviation (one seed: its bootstrap error over the Voronoi cells), beside the
paper's experiments (Fig. 9 / Sec. V B: glycerol and air for spheres and theta = 45 deg
dendrites) and the calibrated model's runs of the experiments (docs/validation/experiments.csv).
g_vs_chi_by_st.png: g against chi at each St node, dendritic and globular families (spheres at
chi = 1 in both), with Eq. (11) of the paper, a correlation of its low-St DEM.
Runs count as in gp_sweep's table: at rest, or at the time limit with at most 5 % awake or on
a plateau of g (drift over the last fifth within the run's standard error). Where runs below
St = 10 were made with sleeping grains (the sweeps before 2026-12-17, runs/tables_bulk_sleeping),
that St range is shaded: they are biased low there (docs/validation.md section 13).
Needs Debian's python3-matplotlib (call /usr/bin/python3).
"""
import collections
import csv
import glob
import json
import math
import os
import re
import sys

import matplotlib

import run_rules

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

runs = sys.argv[1] if len(sys.argv) > 1 else "runs/tables_bulk"
img = sys.argv[2] if len(sys.argv) > 2 else "docs/img"
suffix = sys.argv[3] if len(sys.argv) > 3 else ""

nodes = collections.defaultdict(list)  # (shape, st) -> [(g, se)]
chi_of = {}
slept_below_10 = []  # St of counted runs below St = 10 made with sleeping grains
for path in sorted(glob.glob(os.path.join(runs, "*.result.json"))):
    m = re.match(r"(.+)_st[^_]+_s(\d+)\.result\.json$", os.path.basename(path))
    if not m:
        continue
    r = json.load(open(path))
    if not run_rules.counts(path, r):
        continue
    shape = m.group(1)
    st = r["groups"]["stokes_number"]
    nodes[(shape, round(math.log10(st), 6))].append((r["g_omega"], r["g_omega_bootstrap_se"]))
    if st < 10 * (1 - 1e-6) and str(r.get("inputs", {}).get("sleep", "true")).lower() not in ("false", "0", "no", "off"):
        slept_below_10.append(st)
    chi_of[shape] = r["chi"]


def stat(v):
    g = [x for x, _ in v]
    mean = sum(g) / len(g)
    if len(g) > 1:
        return mean, math.sqrt(sum((x - mean) ** 2 for x in g) / (len(g) - 1)), len(g)
    return mean, v[0][1], 1


shapes = sorted(chi_of, key=lambda s: chi_of[s])
family = {s: ("globular" if s.startswith("globular") else "dendritic" if s.startswith("dendrite") else "both") for s in shapes}

# g against St.
fig, ax = plt.subplots(figsize=(10, 5))
cmap = plt.get_cmap("viridis")
for k, s in enumerate(shapes):
    pts = sorted((lst, *stat(v)) for (sh, lst), v in nodes.items() if sh == s)
    if not pts:
        continue
    x = [10 ** p[0] for p in pts]
    style = "o-" if family[s] != "globular" else "s--"
    ax.errorbar(x, [p[1] for p in pts], yerr=[p[2] for p in pts], fmt=style, ms=4, capsize=2,
                color=cmap(k / max(1, len(shapes) - 1)), label=f"{s} (chi = {chi_of[s]:.3f}), DEM sweep")
exp_rows = list(csv.DictReader(open("docs/validation/experiments.csv")))
for shape, colour in (("sphere", "tab:red"), ("dendrite45", "tab:orange")):
    rows = [r for r in exp_rows if r["shape"] == shape]
    ax.errorbar([float(r["st"]) for r in rows], [float(r["g_dem"]) for r in rows], yerr=[float(r["g_dem_sd"]) for r in rows],
                fmt="^", mfc="none", color=colour, ms=7, capsize=2, label=f"{shape}: experiment cases, calibrated DEM")
    e = [r for r in rows if r["g_exp"]]
    ax.errorbar([float(r["st"]) for r in e], [float(r["g_exp"]) for r in e], yerr=[float(r["g_exp_err"]) for r in e],
                fmt="*", color=colour, ms=12, capsize=3, label=f"{shape}: experiment (paper, Sec. V B)")
ax.set_xscale("log")
# Runs with sleeping grains below St = 10 pack looser than without (docs/validation.md section 13).
if slept_below_10:
    ax.axvspan(ax.get_xlim()[0], max(slept_below_10) * 1.2, color="0.85", alpha=0.5, zorder=0,
               label="runs with sleeping grains: biased low (validation.md §13)")
ax.set_xlabel("St (Eq. 9)")
ax.set_ylabel("g (Voronoi, in Omega)")
ax.set_title(f"Packing fraction against Stokes number: table sweep, {runs} (finished nodes)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=6.5, loc="upper left", bbox_to_anchor=(1.01, 1))
fig.tight_layout()
fig.savefig(os.path.join(img, f"g_vs_st{suffix}.png"), dpi=130)

# g against chi at each St node, both families.
sts = sorted({lst for (_, lst) in nodes})
fig, ax = plt.subplots(figsize=(10, 5))
max_replicas = max(len(v) for v in nodes.values())
for k, lst in enumerate(sts):
    colour = plt.get_cmap("plasma")(k / max(1, len(sts) - 1))
    for fam, style in (("dendritic", "o-"), ("globular", "s--")):
        pts = sorted((chi_of[s], *stat(v)) for (s, l), v in nodes.items() if l == lst and family[s] in (fam, "both"))
        # A family's line needs a shape of its own beside the shared spheres; one that lacks
        # shapes or seeds is said to be partial.
        if not any(l == lst and family[s] == fam for (s, l) in nodes):
            continue
        n_fam = sum(1 for s in shapes if family[s] in (fam, "both"))
        partial = len(pts) < n_fam or min(p[3] for p in pts) < max_replicas
        ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts], fmt=style, ms=4, capsize=2, color=colour,
                    label=f"{fam}, St = {10 ** lst:.3g}" + (" (partial)" if partial else ""))
chi = [0.5 + 0.005 * i for i in range(101)]
ax.plot(chi, [0.616 + 0.084 * (1 - c) - 1.340 * (1 - c) ** 2 for c in chi], "k:", label="Eq. (11), correlation")
ax.set_xlabel("chi = d_env / l_env")
ax.set_ylabel("g (Voronoi, in Omega)")
ax.set_title(f"Packing fraction against shape at each St node: {runs} (finished nodes)")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1))
fig.tight_layout()
fig.savefig(os.path.join(img, f"g_vs_chi_by_st{suffix}.png"), dpi=130)
print(f"{len(nodes)} nodes from {sum(len(v) for v in nodes.values())} runs: {os.path.join(img, f'g_vs_st{suffix}.png')}, "
      f"{os.path.join(img, f'g_vs_chi_by_st{suffix}.png')}")
