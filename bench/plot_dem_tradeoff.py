#!/usr/bin/python3
"""The DEM's cost against its error: groups of replica runs of one case, each made with other
numerics, as steps to rest (a cost that does not depend on the machine) and wall time against the
group's mean g_Omega with its standard error (docs/benchmarks.md §5).

  bench/plot_dem_tradeoff.py [--markdown] OUT.png LABEL=GLOB [LABEL=GLOB ...]

The first group is the reference: its mean ± se is the shaded band. --markdown also prints the
table of the groups (runs, mean steps, mean wall, g mean ± se, difference from the reference ± se).
Needs python3-matplotlib (/usr/bin/python3).
"""
import glob
import json
import math
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def group(label, pattern):
    runs = []
    for path in sorted(glob.glob(pattern)):
        with open(path) as f:
            r = json.load(f)
        runs.append((r["g_omega"], r["run"]["steps"], r["run"]["wall_time_s"]))
    if len(runs) < 2:
        sys.exit(f"{label}: {pattern} matches {len(runs)} result(s); a group needs two or more")
    g = [x[0] for x in runs]
    return {"label": label, "n": len(runs), "g": statistics.mean(g), "se": statistics.stdev(g) / math.sqrt(len(g)),
            "steps": statistics.mean(x[1] for x in runs), "wall": statistics.mean(x[2] for x in runs)}


def main(argv):
    markdown = "--markdown" in argv
    args = [a for a in argv[1:] if a != "--markdown"]
    if len(args) < 3:
        sys.exit(__doc__)
    out, specs = args[0], args[1:]
    groups = [group(*s.rsplit("=", 1)) for s in specs]
    ref = groups[0]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    for ax, key, xlabel in ((axes[0], "steps", "steps to rest (mean over the replicas)"),
                            (axes[1], "wall", "wall time to rest, one thread (s, mean; runs beside others)")):
        ax.axhspan(ref["g"] - ref["se"], ref["g"] + ref["se"], color="0.85", zorder=0, label=f"{ref['label']} ± se")
        for k, gr in enumerate(groups):
            ax.errorbar(gr[key], gr["g"], yerr=gr["se"], fmt="o", capsize=3)
            ax.annotate(f"{gr['label']} ({gr['n']})", (gr[key], gr["g"]), textcoords="offset points",
                        xytext=(5, 4 if k % 2 == 0 else -11), fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("g_Omega, mean ± se over the replicas")
    axes[0].legend(fontsize=8, loc="lower left")
    fig.suptitle("DEM numerics: cost against packing fraction (glycerol theta = 45 deg dendrites, 180 grains, no sleeping)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    if markdown:
        print("| numerics | runs | steps (mean) | wall (s, mean) | g_Ω ± se | − " + ref["label"] + " |")
        print("|---|---|---|---|---|---|")
        for gr in groups:
            d = "–" if gr is ref else f"{gr['g'] - ref['g']:+.4f} ± {math.hypot(gr['se'], ref['se']):.4f}"
            print(f"| {gr['label']} | {gr['n']} | {gr['steps']:,.0f} | {gr['wall']:.0f} | {gr['g']:.4f} ± {gr['se']:.4f} | {d} |")


if __name__ == "__main__":
    main(sys.argv)
