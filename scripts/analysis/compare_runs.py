#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compare groups of gp_dem runs: per run g_Omega, bed height, steps, simulated and wall time;
per group the mean and replica sd; and the difference of the group means with its error.

Usage: compare_runs.py LABEL=GLOB [LABEL=GLOB ...]
  e.g. compare_runs.py 'K=1=runs/speed/periodic180/d45g_s?.result.json' \
                       'K=32=runs/speed/periodic180/d45g_ff32_s?.result.json'
(the label is everything before the last '=' that precedes the glob). Prints Markdown.
"""
import glob
import json
import math
import statistics
import sys


def row(path):
    with open(path) as f:
        j = json.load(f)
    r = j["run"]
    return {
        "file": path.split("/")[-1],
        "g": j["g_omega"],
        "se": j.get("g_omega_bootstrap_se") or 0.0,
        "bed": j["bed_height_m"],
        "steps": r["steps"],
        "sim": r["sim_time_s"],
        "wall": r["wall_time_s"],
        "status": j["status"],
    }


def mean_sd(xs):
    return statistics.mean(xs), (statistics.stdev(xs) if len(xs) > 1 else float("nan"))


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    groups = []
    for arg in argv[1:]:
        label, sep, pattern = arg.rpartition("=")
        if not sep or not label:
            sys.exit(f"compare_runs.py: '{arg}' is not LABEL=GLOB")
        files = sorted(glob.glob(pattern))
        if not files:
            sys.exit(f"compare_runs.py: no file matches {pattern} (group {label})")
        groups.append((label, [row(p) for p in files]))
    print("| group | run | g_Ω ± se | bed height (m) | steps | simulated (s) | wall (s) | status |")
    print("|---|---|---|---|---|---|---|---|")
    for label, rows in groups:
        for r in rows:
            print(f"| {label} | {r['file']} | {r['g']:.4f} ± {r['se']:.4f} | {r['bed']:.4f} | {r['steps']} | "
                  f"{r['sim']:.1f} | {r['wall']:.1f} | {r['status']} |")
    print()
    print("| group | runs | g_Ω mean ± sd | bed height mean ± sd (m) | wall mean (s) |")
    print("|---|---|---|---|---|")
    stats = []
    for label, rows in groups:
        g, gsd = mean_sd([r["g"] for r in rows])
        b, bsd = mean_sd([r["bed"] for r in rows])
        w = statistics.mean([r["wall"] for r in rows])
        stats.append((label, len(rows), g, gsd, b, bsd))
        print(f"| {label} | {len(rows)} | {g:.4f} ± {gsd:.4f} | {b:.4f} ± {bsd:.4f} | {w:.1f} |")
    if len(stats) >= 2:
        print()
        ref = stats[0]
        for s in stats[1:]:
            dg = s[2] - ref[2]
            eg = math.sqrt(s[3] ** 2 / s[1] + ref[3] ** 2 / ref[1])
            db = s[4] - ref[4]
            eb = math.sqrt(s[5] ** 2 / s[1] + ref[5] ** 2 / ref[1])
            print(f"{s[0]} − {ref[0]}: Δg_Ω = {dg:+.4f} ± {eg:.4f}, Δ bed height = {db:+.4f} ± {eb:.4f} m "
                  f"(error of the difference of the means)")


if __name__ == "__main__":
    main(sys.argv)
