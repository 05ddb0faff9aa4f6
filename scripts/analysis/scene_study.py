#!/usr/bin/python3
"""The scene study behind docs/benchmarks.md section 8 and docs/validation.md section 11: walled
10 d boxes against lateral periodic 6 d boxes, from the result files.

usage: scripts/analysis/scene_study.py   (from the repository root; prints markdown tables)

1. The table sweep's theta = 45 deg dendrites at St = 10 and 0.01: walled, 500 grains
   (runs/tables/dendrite45_st*_s*) against periodic, 180 and 120 grains (runs/size_study/).
2. The experiment cases with the calibrated model: walled (runs/experiments/ spheres,
   runs/experiments_vol/ dendrites) against periodic (runs/experiments_periodic/).
Per set: the seeds' g_Omega, their mean and sample sd, the mean bootstrap se of one run, the
mean cell count in Omega, the mean wall time of a run (one thread; the machine's other core was
busy throughout, so the times compare with each other, not with an idle machine).
"""
import glob
import json
import math
import os


def load(pattern):
    out = []
    for p in sorted(glob.glob(pattern)):
        r = json.load(open(p))
        out.append((r["g_omega"], r["g_omega_bootstrap_se"], r["n_cells_omega"], r["run"]["wall_time_s"], r["status"]))
    return out


def row(label, runs, ref=None):
    if not runs:
        return f"| {label} | – | – | – | – | – | – | – |", None
    g = [x[0] for x in runs]
    m = sum(g) / len(g)
    sd = math.sqrt(sum((x - m) ** 2 for x in g) / (len(g) - 1)) if len(g) > 1 else float("nan")
    se = sum(x[1] for x in runs) / len(runs)
    cells = sum(x[2] for x in runs) / len(runs)
    wall = sum(x[3] for x in runs) / len(runs)
    diff = "–"
    if ref is not None and len(g) > 1 and ref[2] > 1:
        d = m - ref[0]
        e = math.sqrt(sd ** 2 / len(g) + ref[1] ** 2 / ref[2])
        diff = f"{d:+.4f} ± {e:.4f}"
    seeds = ", ".join(f"{x:.4f}" for x in g)
    return f"| {label} | {seeds} | {m:.4f} | {sd:.4f} | {se:.4f} | {cells:.0f} | {wall:.0f} | {diff} |", (m, sd, len(g))


head = "| scene | seeds: g_Ω | mean | sd | se of one run | cells in Ω | wall per run (s) | mean − walled (± se) |\n|---|---|---|---|---|---|---|---|"
print("Table sweep cases, θ = 45° dendrites (`precompute/sweeps/size_study.sweep`):\n")
for st in ("st1e1", "st1e-2"):
    print(f"St node {st[2:]}:\n")
    print(head)
    line, ref = row("walled 10 d, 500 grains", load(f"runs/tables/dendrite45_{st}_s*.result.json"))
    print(line)
    for n in ("180", "120"):
        print(row(f"periodic 6 d, {n} grains", load(f"runs/size_study/p6n{n}_{st}_s*.result.json"), ref)[0])
    print()
print("Experiment cases, calibrated model (`make_case.sh`, `LATERAL=periodic`):\n")
print(head)
for shape, walled in (("sphere", "runs/experiments"), ("dendrite45", "runs/experiments_vol")):
    for fluid in ("glycerol", "air"):
        line, ref = row(f"{shape} {fluid}, walled", load(f"{walled}/{shape}_{fluid}_s[0-9].result.json"))
        print(line)
        print(row(f"{shape} {fluid}, periodic", load(f"runs/experiments_periodic/{shape}_{fluid}_s[0-9].result.json"), ref)[0])
